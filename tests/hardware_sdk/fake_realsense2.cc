// A stand-in librealsense2: the C functions the realsense_camera plugin resolves, serving
// depth frames from files. Configured by environment variables (read at
// rs2_create_context): FAKE_RS2_DEPTH_DIR (depth images in metres, any format
// ggtwin reads; played in name order, looping), FAKE_RS2_DEPTH_SCALE (metres per unit,
// default the SR300's 0.000125), FAKE_RS2_DEVICES (connected cameras, default 1),
// FAKE_RS2_FAIL (name of one function that reports an error), FAKE_RS2_STOP_AFTER
// (frames served before the stream stalls, default never).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "ggtwin/depth_io.h"
#include "rs2_api.h"

struct rs2_error {
  std::string message;
  std::string function;
};
struct rs2_context {
  int devices = 1;
};
struct rs2_device_list {
  int count = 0;
};
struct rs2_config {
  int width = 0, height = 0, fps = 0;
  bool depth = false;
};
struct rs2_stream_profile {
  rs2_intrinsics intrinsics{};
};
struct rs2_sensor {
  float scale = 0.0f;
};
struct DepthData {
  int width = 0, height = 0;
  std::vector<std::uint16_t> units;
  unsigned long long number = 0;
};
struct rs2_frame {
  std::shared_ptr<DepthData> data;
  bool composite = false;
};
struct rs2_pipeline {
  rs2_config config;
  std::vector<std::shared_ptr<DepthData>> frames;
  std::size_t next = 0;
  unsigned long long served = 0;
  unsigned long long stop_after = ~0ull;
  bool started = false;
  std::chrono::steady_clock::time_point last{};
};
struct rs2_pipeline_profile {
  int unused = 0;
};

namespace {

std::atomic<int> g_live_frames{0};
rs2_stream_profile g_profile;
float g_scale = 0.000125f;

std::string env(const char* name, const std::string& fallback = "") {
  const char* v = std::getenv(name);
  return v != nullptr ? v : fallback;
}

// True (and *error set) when FAKE_RS2_FAIL names this function.
bool fail(const char* fn, rs2_error** error) {
  if (env("FAKE_RS2_FAIL") != fn) return false;
  *error = new rs2_error{"injected failure", fn};
  return true;
}

rs2_frame* new_frame(std::shared_ptr<DepthData> d, bool composite) {
  ++g_live_frames;
  return new rs2_frame{std::move(d), composite};
}

std::shared_ptr<DepthData> next_frame(rs2_pipeline* p) {
  if (p->frames.empty() || p->served >= p->stop_after) return nullptr;
  auto src = p->frames[p->next];
  p->next = (p->next + 1) % p->frames.size();
  auto d = std::make_shared<DepthData>(*src);
  d->number = ++p->served;
  p->last = std::chrono::steady_clock::now();
  return d;
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int fake_rs2_live_frames() { return g_live_frames; }

int rs2_get_api_version(rs2_error** error) {
  if (fail("rs2_get_api_version", error)) return 0;
  return 25500;  // 2.55.0
}
const char* rs2_get_error_message(const rs2_error* error) { return error->message.c_str(); }
const char* rs2_get_failed_function(const rs2_error* error) { return error->function.c_str(); }
void rs2_free_error(rs2_error* error) { delete error; }

rs2_context* rs2_create_context(int api_version, rs2_error** error) {
  if (fail("rs2_create_context", error)) return nullptr;
  if (api_version / 10000 != 2) {
    *error = new rs2_error{"API version mismatch", "rs2_create_context"};
    return nullptr;
  }
  g_scale = std::stof(env("FAKE_RS2_DEPTH_SCALE", "0.000125"));
  return new rs2_context{std::stoi(env("FAKE_RS2_DEVICES", "1"))};
}
void rs2_delete_context(rs2_context* context) { delete context; }
rs2_device_list* rs2_query_devices(const rs2_context* context, rs2_error** error) {
  if (fail("rs2_query_devices", error)) return nullptr;
  return new rs2_device_list{context->devices};
}
int rs2_get_device_count(const rs2_device_list* list, rs2_error** error) {
  if (fail("rs2_get_device_count", error)) return 0;
  return list->count;
}
void rs2_delete_device_list(rs2_device_list* list) { delete list; }

rs2_config* rs2_create_config(rs2_error** error) {
  if (fail("rs2_create_config", error)) return nullptr;
  return new rs2_config{};
}
void rs2_delete_config(rs2_config* config) { delete config; }
void rs2_config_enable_stream(rs2_config* config, rs2_stream stream, int /*index*/, int width,
                              int height, rs2_format format, int framerate, rs2_error** error) {
  if (fail("rs2_config_enable_stream", error)) return;
  if (stream != RS2_STREAM_DEPTH || format != RS2_FORMAT_Z16) {
    *error = new rs2_error{"the fake serves Z16 depth only", "rs2_config_enable_stream"};
    return;
  }
  *config = rs2_config{width, height, framerate, true};
}

rs2_pipeline* rs2_create_pipeline(rs2_context* /*ctx*/, rs2_error** error) {
  if (fail("rs2_create_pipeline", error)) return nullptr;
  return new rs2_pipeline{};
}
void rs2_delete_pipeline(rs2_pipeline* pipe) { delete pipe; }

rs2_pipeline_profile* rs2_pipeline_start_with_config(rs2_pipeline* pipe, rs2_config* config,
                                                     rs2_error** error) {
  if (fail("rs2_pipeline_start_with_config", error)) return nullptr;
  if (!config->depth) {
    *error = new rs2_error{"no stream enabled", "rs2_pipeline_start_with_config"};
    return nullptr;
  }
  pipe->config = *config;
  std::vector<std::filesystem::path> files;
  const std::filesystem::path dir = env("FAKE_RS2_DEPTH_DIR");
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    const ggtwin::DepthImage img = ggtwin::read_depth_image(f);
    if (img.width != config->width || img.height != config->height) continue;
    auto d = std::make_shared<DepthData>();
    d->width = img.width;
    d->height = img.height;
    for (float m : img.depth_m) {
      d->units.push_back(std::isfinite(m) ? static_cast<std::uint16_t>(std::lround(m / g_scale))
                                          : std::uint16_t{0});
    }
    pipe->frames.push_back(d);
  }
  if (pipe->frames.empty()) {
    *error = new rs2_error{
        "Couldn't resolve requests (no frames of the requested size in " + dir.string() + ")",
        "rs2_pipeline_start_with_config"};
    return nullptr;
  }
  const std::string stop_after = env("FAKE_RS2_STOP_AFTER");
  if (!stop_after.empty()) pipe->stop_after = std::stoull(stop_after);
  // The SR300's 640x480 depth calibration, scaled to the stream.
  const double s = config->width / 640.0;
  g_profile.intrinsics = rs2_intrinsics{config->width,
                                        config->height,
                                        static_cast<float>(310.21 * s),
                                        static_cast<float>(245.26 * s),
                                        static_cast<float>(472.95 * s),
                                        static_cast<float>(472.95 * s),
                                        RS2_DISTORTION_NONE,
                                        {0.1f, 0.2f, 0.0f, 0.0f, 0.0f}};
  pipe->started = true;
  return new rs2_pipeline_profile{};
}
void rs2_pipeline_stop(rs2_pipeline* pipe, rs2_error** error) {
  if (fail("rs2_pipeline_stop", error)) return;
  pipe->started = false;
}
void rs2_delete_pipeline_profile(rs2_pipeline_profile* profile) { delete profile; }

rs2_frame* rs2_pipeline_wait_for_frames(rs2_pipeline* pipe, unsigned int timeout_ms,
                                        rs2_error** error) {
  if (fail("rs2_pipeline_wait_for_frames", error)) return nullptr;
  auto d = pipe->started ? next_frame(pipe) : nullptr;
  if (!d) {
    *error = new rs2_error{"Frame didn't arrive within " + std::to_string(timeout_ms),
                           "rs2_pipeline_wait_for_frames"};
    return nullptr;
  }
  return new_frame(d, true);
}
int rs2_pipeline_poll_for_frames(rs2_pipeline* pipe, rs2_frame** output_frame, rs2_error** error) {
  if (fail("rs2_pipeline_poll_for_frames", error)) return 0;
  const auto period = std::chrono::duration<double>(1.0 / std::max(1, pipe->config.fps));
  if (!pipe->started || std::chrono::steady_clock::now() - pipe->last < period) return 0;
  auto d = next_frame(pipe);
  if (!d) return 0;
  *output_frame = new_frame(d, true);
  return 1;
}

int rs2_embedded_frames_count(rs2_frame* composite, rs2_error** /*error*/) {
  return composite->composite ? 1 : 0;
}
rs2_frame* rs2_extract_frame(rs2_frame* composite, int index, rs2_error** error) {
  if (index != 0 || !composite->composite) {
    *error = new rs2_error{"bad index", "rs2_extract_frame"};
    return nullptr;
  }
  return new_frame(composite->data, false);
}
void rs2_release_frame(rs2_frame* frame) {
  if (frame == nullptr) return;
  --g_live_frames;
  delete frame;
}
const void* rs2_get_frame_data(const rs2_frame* frame, rs2_error** error) {
  if (fail("rs2_get_frame_data", error)) return nullptr;
  return frame->data->units.data();
}
int rs2_get_frame_width(const rs2_frame* frame, rs2_error** /*error*/) {
  return frame->data->width;
}
int rs2_get_frame_height(const rs2_frame* frame, rs2_error** /*error*/) {
  return frame->data->height;
}
int rs2_get_frame_stride_in_bytes(const rs2_frame* frame, rs2_error** /*error*/) {
  return frame->data->width * 2;
}
unsigned long long rs2_get_frame_number(const rs2_frame* frame, rs2_error** /*error*/) {
  return frame->data->number;
}
const rs2_stream_profile* rs2_get_frame_stream_profile(const rs2_frame* /*frame*/,
                                                       rs2_error** error) {
  if (fail("rs2_get_frame_stream_profile", error)) return nullptr;
  return &g_profile;
}
void rs2_get_video_stream_intrinsics(const rs2_stream_profile* mode, rs2_intrinsics* intrinsics,
                                     rs2_error** error) {
  if (fail("rs2_get_video_stream_intrinsics", error)) return;
  *intrinsics = mode->intrinsics;
}
rs2_sensor* rs2_get_frame_sensor(const rs2_frame* /*frame*/, rs2_error** error) {
  if (fail("rs2_get_frame_sensor", error)) return nullptr;
  return new rs2_sensor{g_scale};
}
float rs2_get_depth_scale(rs2_sensor* sensor, rs2_error** error) {
  if (fail("rs2_get_depth_scale", error)) return 0.0f;
  return sensor->scale;
}
void rs2_delete_sensor(rs2_sensor* sensor) { delete sensor; }

}  // extern "C"
