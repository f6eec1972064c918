// Keras HDF5 -> NetworkModel.
//
// Padding. TensorFlow's "SAME" convolution (stride s, kernel k, dilation d, effective
// kernel ke = (k-1)*d + 1) produces out = ceil(in / s) and pads the input by
//   P = max((out - 1) * s + ke - in, 0),   top/left = floor(P / 2), bottom/right = P - top,
// i.e. any odd padding goes to the bottom/right (tensorflow/core/framework/
// kernel_shape_util: GetWindowedOutputSizeVerbose). Layer's pad_top/left/bottom/right
// hold exactly that. "VALID" pads nothing: out = floor((in - ke) / s) + 1.
//
// Conv2DTranspose. Keras 2 computes the output length with deconv_length: in * s for
// "same", in * s + max(k - s, 0) for "valid", and calls tf.nn.conv2d_transpose, which
// is conv2d_backprop_input: the gradient, with respect to its input, of the forward
// SAME/VALID conv2d that maps an input of the requested output length L to `in`. That
// forward conv computes y[o] = sum_j x[o*s + j - top] * w[j], so its gradient is
//   dx[i] = sum_{o, j : o*s + j - top = i} dy[o] * w[j],   0 <= i < L.
// PyTorch's ConvTranspose2d (the documented Layer semantics) is the same scatter,
//   out[o*s + j - pad_top] += in[o] * w[j],
// over the "full" output of length (in - 1)*s + k, cropped by pad_top at the start
// and pad_bottom at the end, then extended by output_pad at the end. Both index the
// kernel as w[j] with the same j (TF's conv2d is a cross-correlation and its
// transpose is its exact adjoint, as PyTorch's is), so NO spatial flip is needed
// (only Keras' Theano backend flips kernels; that backend is refused below).
// For "same": the forward conv from L = in*s has P = max((in-1)*s + k - in*s, 0)
// = max(k - s, 0) and top = floor(P/2), so
//   k >= s: pad_top = floor((k-s)/2), pad_bottom = (k-s) - pad_top, output_pad = 0
//           ((in-1)*s + k - (k-s) = in*s);
//   k <  s: no crop, output_pad = s - k (rows beyond the full output get bias only).
// For "valid": no crop; output_pad = max(s - k, 0) gives in*s + max(k-s, 0).
// The same formulas hold per axis; this importer requires square kernels/strides.
//
// Weights. Conv2D kernels are stored [kh][kw][in][out] (HWIO) and become PyTorch
// [out][in][kh][kw]; Conv2DTranspose kernels are [kh][kw][out][in] (the forward conv's
// HWIO, whose "in" is the transpose's output) and become [in][out][kh][kw].
#include "ggcnn/keras_hdf5_import.h"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ggcnn/architectures.h"
#include "ggcnn/model_error.h"

namespace ggcnn {
namespace {

using nlohmann::json;

// Owns one HDF5 identifier.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  [[nodiscard]] hid_t get() const { return id_; }
  [[nodiscard]] bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  Closer close_;
};

// HDF5 prints its error stack to stderr by default; errors here become ModelError.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// Bounds on what a config may ask for, so the size arithmetic below stays in int range:
// GG-CNN's input is 300 px, its kernels at most 9 and its strides 3.
constexpr int kMaxSizePx = 4096;
constexpr int kMaxKernel = 64;

struct KerasLayer {
  std::string name;
  std::string class_name;
  json config;
  std::vector<std::string> inbound;  // names of the layers feeding it
};

class Importer {
 public:
  explicit Importer(const std::filesystem::path& path)
      : context_(path.string()),
        file_(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose) {
    if (!file_.valid()) fail("cannot open as an HDF5 file");
  }

  NetworkModel run() {
    const std::optional<std::string> backend = string_attribute(file_.get(), "backend");
    if (backend && *backend != "tensorflow") {
      fail("was saved with the Keras " + *backend + " backend; only tensorflow is supported");
    }
    const std::optional<std::string> version = string_attribute(file_.get(), "keras_version");
    const std::optional<std::string> config_text = string_attribute(file_.get(), "model_config");
    if (!config_text) fail("has no model_config attribute (not a Keras model file)");
    json config;
    try {
      config = json::parse(*config_text);
    } catch (const json::exception& e) {
      fail(std::string("model_config is not valid JSON (") + e.what() + ")");
    }
    parse_graph(config);

    NetworkModel model;
    model.architecture = Architecture::ggcnn;
    model.source = context_ + " (Keras " + version.value_or("?") + " HDF5)";
    model.input_size = input_size_;
    int size = input_size_;
    int channels = 1;
    for (const KerasLayer* k : trunk_) {
      model.trunk.push_back(make_layer(*k, size, channels, true));
    }
    const int trunk_size = size;
    const int trunk_channels = channels;
    for (std::size_t h = 0; h < heads_.size(); ++h) {
      size = trunk_size;
      channels = trunk_channels;
      Layer l = make_layer(*heads_[h], size, channels, false);
      if (l.kind != LayerKind::conv || l.out_channels != 1) {
        fail("output layer " + l.name + " is not a 1-filter Conv2D");
      }
      if (size != input_size_) {
        fail("output layer " + l.name + " is " + std::to_string(size) + "x" + std::to_string(size) +
             ", expected the input size " + std::to_string(input_size_));
      }
      model.heads[h] = std::move(l);
    }
    return model;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw ModelError(context_ + ": " + what);
  }

  // --- HDF5 -------------------------------------------------------------------------

  std::vector<std::string> string_array_attribute(hid_t loc, const char* name) const {
    const Handle attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
    if (!attr.valid()) fail(std::string("cannot open attribute ") + name);
    const Handle type(H5Aget_type(attr.get()), H5Tclose);
    const Handle space(H5Aget_space(attr.get()), H5Sclose);
    if (H5Tget_class(type.get()) != H5T_STRING)
      fail(std::string("attribute ") + name + " is not a string");
    const hssize_t count = H5Sget_simple_extent_npoints(space.get());
    if (count < 0) fail(std::string("attribute ") + name + " has no extent");
    const auto n = static_cast<std::size_t>(count);
    std::vector<std::string> out;
    if (H5Tis_variable_str(type.get()) > 0) {
      const Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_size(mem.get(), H5T_VARIABLE);
      H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
      std::vector<char*> ptrs(n, nullptr);
      if (H5Aread(attr.get(), mem.get(), ptrs.data()) < 0)
        fail(std::string("cannot read attribute ") + name);
      for (char* p : ptrs) {
        out.emplace_back(p != nullptr ? p : "");
        H5free_memory(p);
      }
    } else {
      const std::size_t size = H5Tget_size(type.get());
      std::vector<char> buffer(n * size + 1, '\0');
      if (H5Aread(attr.get(), type.get(), buffer.data()) < 0) {
        fail(std::string("cannot read attribute ") + name);
      }
      for (std::size_t i = 0; i < n; ++i) {
        std::string s(buffer.data() + i * size, size);
        s.resize(std::min(s.find('\0'), s.size()));
        out.push_back(std::move(s));
      }
    }
    return out;
  }

  std::optional<std::string> string_attribute(hid_t loc, const char* name) const {
    if (H5Aexists(loc, name) <= 0) return std::nullopt;
    std::vector<std::string> v = string_array_attribute(loc, name);
    if (v.size() != 1) fail(std::string("attribute ") + name + " is not a single string");
    return v.front();
  }

  std::vector<float> dataset(const std::string& path, std::vector<hsize_t>& dims) const {
    const Handle d(H5Dopen2(file_.get(), path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.valid()) fail("missing dataset " + path);
    const Handle type(H5Dget_type(d.get()), H5Tclose);
    if (H5Tget_class(type.get()) != H5T_FLOAT) fail("dataset " + path + " is not floating point");
    const Handle space(H5Dget_space(d.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0 || rank > 8) fail("dataset " + path + " has an unsupported rank");
    dims.assign(static_cast<std::size_t>(rank), 0);
    H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    // Checked before allocating: a file may claim any extent. GG-CNN's largest layer
    // holds 41,472 weights, about a thousandth of this.
    constexpr std::size_t kMaxElements = std::size_t{1} << 26;
    std::size_t n = 1;
    for (hsize_t x : dims) {
      if (x > kMaxElements || (n *= static_cast<std::size_t>(x)) > kMaxElements)
        fail("dataset " + path + " claims more than " + std::to_string(kMaxElements) + " values");
    }
    std::vector<float> data(n);
    if (n > 0 &&
        H5Dread(d.get(), H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0) {
      fail("cannot read dataset " + path);
    }
    return data;
  }

  // The kernel and bias datasets of a layer, named by its weight_names attribute
  // (Keras 2), falling back to <layer>/<layer>/{kernel,bias}:0.
  std::pair<std::string, std::string> weight_paths(const std::string& layer) const {
    const std::string group = "/model_weights/" + layer;
    std::string kernel = group + "/" + layer + "/kernel:0";
    std::string bias = group + "/" + layer + "/bias:0";
    const Handle g(H5Gopen2(file_.get(), group.c_str(), H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail("missing weight group " + group + " for layer " + layer);
    if (H5Aexists(g.get(), "weight_names") > 0) {
      for (const std::string& w : string_array_attribute(g.get(), "weight_names")) {
        auto ends_with = [&](const char* suffix) {
          const std::string s(suffix);
          return w.size() >= s.size() && w.compare(w.size() - s.size(), s.size(), s) == 0;
        };
        if (ends_with("kernel:0")) kernel = group + "/" + w;
        if (ends_with("bias:0")) bias = group + "/" + w;
      }
    }
    return {kernel, bias};
  }

  // --- model_config -------------------------------------------------------------------

  const json& field(const json& obj, const char* key, const std::string& where) const {
    if (!obj.is_object() || !obj.contains(key)) fail(where + " lacks '" + key + "'");
    return obj.at(key);
  }

  int square(const json& cfg, const char* key, const std::string& where) const {
    const json& v = field(cfg, key, where);
    int x = 0;
    if (v.is_number_integer()) {
      x = v.get<int>();
    } else if (v.is_array() && v.size() == 2 && v[0].is_number_integer() && v[0] == v[1]) {
      x = v[0].get<int>();
    } else {
      fail(where + ": " + key + " " + v.dump() + " is not a square integer pair");
    }
    if (x < 1) fail(where + ": " + key + " " + v.dump() + " is not positive");
    if (x > kMaxKernel) fail(where + ": " + key + " " + v.dump() + " is implausibly large");
    return x;
  }

  void parse_graph(const json& config) {
    try {
      const std::string cls = field(config, "class_name", "model_config").get<std::string>();
      if (cls != "Model" && cls != "Functional") {
        fail("model_config is a Keras " + cls + ", expected a functional Model");
      }
      const json& body = field(config, "config", "model_config");
      for (const json& l : field(body, "layers", "model_config")) {
        KerasLayer k;
        k.name = field(l, "name", "layer").get<std::string>();
        k.class_name = field(l, "class_name", "layer " + k.name).get<std::string>();
        k.config = field(l, "config", "layer " + k.name);
        for (const json& node : field(l, "inbound_nodes", "layer " + k.name)) {
          if (!node.is_array()) fail("layer " + k.name + ": unsupported inbound_nodes format");
          for (const json& edge : node) {
            if (!edge.is_array() || edge.empty() || !edge[0].is_string()) {
              fail("layer " + k.name + ": unsupported inbound_nodes format");
            }
            k.inbound.push_back(edge[0].get<std::string>());
          }
        }
        if (!layers_.emplace(k.name, k).second) fail("layer " + k.name + " appears twice");
      }

      const json& inputs = field(body, "input_layers", "model_config");
      if (!inputs.is_array() || inputs.size() != 1) fail("model must have exactly one input");
      const std::string input_name = inputs[0].at(0).get<std::string>();
      const KerasLayer& input = layer(input_name);
      if (input.class_name != "InputLayer") fail("input " + input_name + " is not an InputLayer");
      const json& shape = field(input.config, "batch_input_shape", "input " + input_name);
      if (!shape.is_array() || shape.size() != 4 || !shape[1].is_number_integer() ||
          shape[1] != shape[2] || shape[3] != 1) {
        fail("input shape " + shape.dump() + " is not [batch, n, n, 1]");
      }
      if (shape[1].get<std::int64_t>() < 1 || shape[1].get<std::int64_t>() > kMaxSizePx)
        fail("input shape " + shape.dump() + " is not between 1 and " + std::to_string(kMaxSizePx) +
             " px");
      input_size_ = shape[1].get<int>();

      const json& outputs = field(body, "output_layers", "model_config");
      if (!outputs.is_array() || outputs.size() != 4) {
        fail("model has " + std::to_string(outputs.size()) +
             " outputs, expected 4 (q, cos 2phi, sin 2phi, width)");
      }
      // Keras' GG-CNN returns [pos, cos, sin, width]; names that say otherwise are refused.
      const char* keywords[4] = {"pos", "cos", "sin", "width"};
      for (std::size_t h = 0; h < 4; ++h) {
        const std::string name = outputs[h].at(0).get<std::string>();
        for (std::size_t other = 0; other < 4; ++other) {
          if (other != h && name.find(keywords[other]) != std::string::npos &&
              name.find(keywords[h]) == std::string::npos) {
            fail("output " + std::to_string(h) + " is " + name + ", expected the " + keywords[h] +
                 " head there");
          }
        }
        heads_[h] = &layer(name);
        if (heads_[h]->inbound.size() != 1) fail("output layer " + name + " needs one input");
      }
      const std::string trunk_end = heads_[0]->inbound[0];
      for (const KerasLayer* head : heads_) {
        if (head->inbound[0] != trunk_end) {
          fail("output layers do not all read the same layer (" + head->name + " reads " +
               head->inbound[0] + ", " + heads_[0]->name + " reads " + trunk_end + ")");
        }
      }
      // Walk back from the heads' common input to the InputLayer.
      std::set<std::string> used{input_name};
      for (const KerasLayer* head : heads_) used.insert(head->name);
      std::string at = trunk_end;
      while (at != input_name) {
        const KerasLayer& k = layer(at);
        if (!used.insert(at).second) fail("layer graph has a cycle at " + at);
        if (k.inbound.size() != 1) fail("layer " + at + " is not part of a simple chain");
        trunk_.insert(trunk_.begin(), &k);
        at = k.inbound[0];
      }
      for (const auto& [name, k] : layers_) {
        if (used.count(name) == 0) {
          fail("layer " + name + " is not on the input -> trunk -> heads chain");
        }
      }
    } catch (const json::exception& e) {
      fail(std::string("unexpected model_config structure (") + e.what() + ")");
    }
  }

  const KerasLayer& layer(const std::string& name) const {
    const auto it = layers_.find(name);
    if (it == layers_.end()) fail("model_config refers to unknown layer " + name);
    return it->second;
  }

  // Converts one Keras layer; `size` and `channels` advance to its output.
  Layer make_layer(const KerasLayer& k, int& size, int& channels, bool trunk) const {
    const std::string where = "layer " + k.name;
    const bool transpose = k.class_name == "Conv2DTranspose";
    if (k.class_name != "Conv2D" && !transpose) {
      fail(where + " has unsupported class " + k.class_name +
           " (expected Conv2D or Conv2DTranspose)");
    }
    const json& cfg = k.config;
    try {
      Layer l;
      l.kind = transpose ? LayerKind::conv_transpose : LayerKind::conv;
      l.name = k.name;
      l.in_channels = channels;
      l.out_channels = field(cfg, "filters", where).get<int>();
      l.kernel = square(cfg, "kernel_size", where);
      l.stride = square(cfg, "strides", where);
      l.dilation = cfg.contains("dilation_rate") ? square(cfg, "dilation_rate", where) : 1;
      if (l.out_channels < 1) fail(where + ": filters must be positive");
      if (cfg.contains("data_format") && cfg.at("data_format") != "channels_last") {
        fail(where + ": data_format " + cfg.at("data_format").dump() + " is not channels_last");
      }
      if (transpose && l.dilation != 1) fail(where + ": dilated Conv2DTranspose is not supported");
      if (transpose && cfg.contains("output_padding") && !cfg.at("output_padding").is_null()) {
        fail(where + ": explicit output_padding is not supported");
      }
      const std::string activation = field(cfg, "activation", where).get<std::string>();
      if (activation == "relu") {
        l.relu = true;
      } else if (activation != "linear") {
        fail(where + ": unsupported activation '" + activation + "'");
      }
      if (!trunk && l.relu) fail(where + ": output heads must be linear");
      const std::string padding = field(cfg, "padding", where).get<std::string>();
      if (padding != "same" && padding != "valid") {
        fail(where + ": unsupported padding '" + padding + "'");
      }
      const bool same = padding == "same";
      const int k_eff = (l.kernel - 1) * l.dilation + 1;
      int out = 0;
      if (!transpose) {
        if (same) {
          out = (size + l.stride - 1) / l.stride;
          const int total = std::max((out - 1) * l.stride + k_eff - size, 0);
          l.pad_top = l.pad_left = total / 2;
          l.pad_bottom = l.pad_right = total - total / 2;
        } else {
          if (size < k_eff)
            fail(where + ": input " + std::to_string(size) + " smaller than kernel");
          out = (size - k_eff) / l.stride + 1;
        }
      } else {
        const int excess = l.kernel - l.stride;  // full length minus in*s
        if (same) {
          out = size * l.stride;
          if (excess >= 0) {
            l.pad_top = l.pad_left = excess / 2;
            l.pad_bottom = l.pad_right = excess - excess / 2;
          } else {
            l.output_pad_bottom = l.output_pad_right = -excess;
          }
        } else {
          out = size * l.stride + std::max(excess, 0);
          l.output_pad_bottom = l.output_pad_right = std::max(-excess, 0);
        }
      }

      const bool use_bias = !cfg.contains("use_bias") || cfg.at("use_bias").get<bool>();
      const auto [kernel_path, bias_path] = weight_paths(k.name);
      std::vector<hsize_t> dims;
      const std::vector<float> kernel = dataset(kernel_path, dims);
      const auto kk = static_cast<hsize_t>(l.kernel);
      const auto in = static_cast<hsize_t>(l.in_channels);
      const auto oc = static_cast<hsize_t>(l.out_channels);
      const std::vector<hsize_t> want =
          transpose ? std::vector<hsize_t>{kk, kk, oc, in} : std::vector<hsize_t>{kk, kk, in, oc};
      if (dims != want) {
        auto str = [](const std::vector<hsize_t>& v) {
          std::string s = "[";
          for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
          return s + "]";
        };
        fail(where + ": kernel " + kernel_path + " has shape " + str(dims) + ", expected " +
             str(want) + (transpose ? " (kh, kw, out, in)" : " (kh, kw, in, out)"));
      }
      const std::size_t K = static_cast<std::size_t>(l.kernel);
      const std::size_t I = static_cast<std::size_t>(l.in_channels);
      const std::size_t O = static_cast<std::size_t>(l.out_channels);
      l.weights.assign(K * K * I * O, 0.0f);
      for (std::size_t y = 0; y < K; ++y) {
        for (std::size_t x = 0; x < K; ++x) {
          for (std::size_t i = 0; i < I; ++i) {
            for (std::size_t o = 0; o < O; ++o) {
              if (transpose) {  // [kh][kw][out][in] -> [in][out][kh][kw]
                l.weights[((i * O + o) * K + y) * K + x] = kernel[((y * K + x) * O + o) * I + i];
              } else {  // [kh][kw][in][out] -> [out][in][kh][kw]
                l.weights[((o * I + i) * K + y) * K + x] = kernel[((y * K + x) * I + i) * O + o];
              }
            }
          }
        }
      }
      if (use_bias) {
        l.bias = dataset(bias_path, dims);
        if (dims != std::vector<hsize_t>{oc})
          fail(where + ": bias " + bias_path + " has the wrong shape");
      } else {
        l.bias.assign(O, 0.0f);
      }
      if (out > kMaxSizePx) {
        fail(where + ": output of " + std::to_string(out) + " px is larger than any depth crop");
      }
      size = out;
      channels = l.out_channels;
      return l;
    } catch (const json::exception& e) {
      fail(where + ": unexpected config (" + std::string(e.what()) + ")");
    }
  }

  QuietHdf5 quiet_;
  std::string context_;
  Handle file_;
  std::map<std::string, KerasLayer> layers_;
  std::vector<const KerasLayer*> trunk_;
  std::array<const KerasLayer*, 4> heads_{};
  int input_size_ = 0;
};

}  // namespace

NetworkModel import_keras_hdf5(const std::filesystem::path& path,
                               std::optional<Architecture> expected) {
  if (expected && *expected != Architecture::ggcnn) {
    throw ModelError(path.string() +
                     ": the Keras importer reads the original GG-CNN (ggcnn), but " +
                     architecture_name(*expected) + " was requested");
  }
  return Importer(path).run();
}

}  // namespace ggcnn
