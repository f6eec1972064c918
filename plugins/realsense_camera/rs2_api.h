// The few librealsense2 C API functions ggtwin uses, declared as the SDK publishes
// them (rs.h, rs_context.h, rs_pipeline.h, rs_frame.h, rs_sensor.h). Never linked:
// the plugin resolves them with dlsym; the test fake defines them.
#pragma once

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rs2_error rs2_error;
typedef struct rs2_context rs2_context;
typedef struct rs2_device_list rs2_device_list;
typedef struct rs2_config rs2_config;
typedef struct rs2_pipeline rs2_pipeline;
typedef struct rs2_pipeline_profile rs2_pipeline_profile;
typedef struct rs2_frame rs2_frame;
typedef struct rs2_stream_profile rs2_stream_profile;
typedef struct rs2_sensor rs2_sensor;

typedef enum rs2_stream { RS2_STREAM_ANY = 0, RS2_STREAM_DEPTH = 1 } rs2_stream;
typedef enum rs2_format { RS2_FORMAT_ANY = 0, RS2_FORMAT_Z16 = 1 } rs2_format;
typedef enum rs2_distortion { RS2_DISTORTION_NONE = 0 } rs2_distortion;

typedef struct rs2_intrinsics {
  int width;
  int height;
  float ppx;
  float ppy;
  float fx;
  float fy;
  rs2_distortion model;
  float coeffs[5];
} rs2_intrinsics;

int rs2_get_api_version(rs2_error** error);
const char* rs2_get_error_message(const rs2_error* error);
const char* rs2_get_failed_function(const rs2_error* error);
void rs2_free_error(rs2_error* error);

rs2_context* rs2_create_context(int api_version, rs2_error** error);
void rs2_delete_context(rs2_context* context);
rs2_device_list* rs2_query_devices(const rs2_context* context, rs2_error** error);
int rs2_get_device_count(const rs2_device_list* info_list, rs2_error** error);
void rs2_delete_device_list(rs2_device_list* info_list);

rs2_config* rs2_create_config(rs2_error** error);
void rs2_delete_config(rs2_config* config);
void rs2_config_enable_stream(rs2_config* config, rs2_stream stream, int index, int width,
                              int height, rs2_format format, int framerate, rs2_error** error);

rs2_pipeline* rs2_create_pipeline(rs2_context* ctx, rs2_error** error);
void rs2_delete_pipeline(rs2_pipeline* pipe);
rs2_pipeline_profile* rs2_pipeline_start_with_config(rs2_pipeline* pipe, rs2_config* config,
                                                     rs2_error** error);
void rs2_pipeline_stop(rs2_pipeline* pipe, rs2_error** error);
void rs2_delete_pipeline_profile(rs2_pipeline_profile* profile);
rs2_frame* rs2_pipeline_wait_for_frames(rs2_pipeline* pipe, unsigned int timeout_ms,
                                        rs2_error** error);
int rs2_pipeline_poll_for_frames(rs2_pipeline* pipe, rs2_frame** output_frame, rs2_error** error);

int rs2_embedded_frames_count(rs2_frame* composite, rs2_error** error);
rs2_frame* rs2_extract_frame(rs2_frame* composite, int index, rs2_error** error);
void rs2_release_frame(rs2_frame* frame);
const void* rs2_get_frame_data(const rs2_frame* frame, rs2_error** error);
int rs2_get_frame_width(const rs2_frame* frame, rs2_error** error);
int rs2_get_frame_height(const rs2_frame* frame, rs2_error** error);
int rs2_get_frame_stride_in_bytes(const rs2_frame* frame, rs2_error** error);
unsigned long long rs2_get_frame_number(const rs2_frame* frame, rs2_error** error);
const rs2_stream_profile* rs2_get_frame_stream_profile(const rs2_frame* frame, rs2_error** error);
void rs2_get_video_stream_intrinsics(const rs2_stream_profile* mode, rs2_intrinsics* intrinsics,
                                     rs2_error** error);
rs2_sensor* rs2_get_frame_sensor(const rs2_frame* frame, rs2_error** error);
float rs2_get_depth_scale(rs2_sensor* sensor, rs2_error** error);
void rs2_delete_sensor(rs2_sensor* sensor);

#ifdef __cplusplus
}
#endif
