// The layer configuration of a Keras HDF5 model (its model_config attribute, JSON) on
// arbitrary text, in a real HDF5 file written by this harness: every Conv2D and
// Conv2DTranspose the text names gets kernel and bias datasets of the shape its config
// asks for (channels followed in list order), so the importer's graph walk, padding
// arithmetic and weight reads are all reached. Refused with a ModelError, or imported.
#include <hdf5.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fuzz_input.h"
#include "ggcnn/keras_hdf5_import.h"

namespace {

using nlohmann::json;

void string_attribute(hid_t loc, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  if (attr >= 0) {
    std::string padded = value.empty() ? std::string(1, '\0') : value;
    H5Awrite(attr, type, padded.data());
    H5Aclose(attr);
  }
  H5Sclose(space);
  H5Tclose(type);
}

void float_dataset(hid_t file, const std::string& path, const std::vector<hsize_t>& dims) {
  hsize_t n = 1;
  for (const hsize_t d : dims) n *= d;
  if (n == 0 || n > 65536) return;  // GG-CNN's largest layer holds 41472
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t d =
      H5Dcreate2(file, path.c_str(), H5T_IEEE_F32LE, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  if (d >= 0) {
    const std::vector<float> values(n, 0.01f);
    H5Dwrite(d, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(d);
  }
  H5Sclose(space);
  H5Pclose(lcpl);
}

hsize_t square(const json& v) {
  if (v.is_number_unsigned()) return v.get<hsize_t>();
  if (v.is_array() && !v.empty() && v[0].is_number_unsigned()) return v[0].get<hsize_t>();
  return 0;
}

// Weights for the convolutions `config_text` names, where it is JSON of that shape.
void add_weights(hid_t file, const std::string& config_text) {
  const json config = json::parse(config_text, nullptr, false);
  if (!config.is_object() || !config.contains("config") || !config["config"].is_object()) return;
  const json& layers = config["config"].value("layers", json::array());
  if (!layers.is_array()) return;
  std::map<std::string, hsize_t> channels_of;  // output channels by layer name
  for (const json& l : layers) {
    if (!l.is_object() || !l.contains("name") || !l["name"].is_string()) continue;
    const std::string name = l["name"].get<std::string>();
    hsize_t in = 1;  // an InputLayer's, or a layer whose input is not known
    const json nodes = l.value("inbound_nodes", json());
    if (nodes.is_array() && !nodes.empty() && nodes[0].is_array() && !nodes[0].empty() &&
        nodes[0][0].is_array() && !nodes[0][0].empty() && nodes[0][0][0].is_string()) {
      const auto it = channels_of.find(nodes[0][0][0].get<std::string>());
      if (it != channels_of.end()) in = it->second;
    }
    channels_of[name] = in;
    const json cls = l.value("class_name", json());
    const json cfg = l.value("config", json());
    if (!cls.is_string() || !cfg.is_object()) continue;
    const bool transpose = cls == "Conv2DTranspose";
    if (cls != "Conv2D" && !transpose) continue;
    const hsize_t k = square(cfg.value("kernel_size", json()));
    const hsize_t out = square(cfg.value("filters", json()));
    if (k == 0 || out == 0) continue;
    const std::string group = "/model_weights/" + name + "/" + name;
    float_dataset(
        file, group + "/kernel:0",
        transpose ? std::vector<hsize_t>{k, k, out, in} : std::vector<hsize_t>{k, k, in, out});
    float_dataset(file, group + "/bias:0", {out});
    channels_of[name] = out;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string config_text(reinterpret_cast<const char*>(data), size);
  if (config_text.find('\0') != std::string::npos) return 0;  // not storable as a C string
  const auto file = ggtwin::fuzz::scratch_file(".h5");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) std::abort();
  string_attribute(f, "backend", "tensorflow");
  string_attribute(f, "keras_version", "2.1.5");
  string_attribute(f, "model_config", config_text);
  add_weights(f, config_text);
  H5Fclose(f);
  ggtwin::fuzz::expect_refusal_or_success([&] { (void)ggcnn::import_keras_hdf5(file); });
  return 0;
}
