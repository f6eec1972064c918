#include "ggcnn/torch_legacy_import.h"

#include <bit>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <typeinfo>

#include "ggcnn/model_error.h"
#include "pickle_machine.h"

namespace ggcnn {

static_assert(std::endian::native == std::endian::little,
              "the torch importer assumes a little-endian host");

namespace {

using pickle::Value;
using pickle::ValuePtr;
using Kind = pickle::Value::Kind;

// torch.serialization.MAGIC_NUMBER = 0x1950a86a20f9469cfc6c, as pickled by LONG1
// (little-endian two's complement).
constexpr unsigned char kTorchMagic[] = {0x6c, 0xfc, 0x9c, 0x46, 0xf9,
                                         0x20, 0x6a, 0xa8, 0x50, 0x19};
constexpr std::int64_t kProtocolVersion = 1001;

struct StorageRef {
  std::string key;
  std::string type;  // e.g. "FloatStorage"
  std::int64_t numel = 0;
};

struct TensorRef {
  StorageRef storage;
  std::int64_t offset = 0;
  std::vector<std::int64_t> size, stride;
};

std::size_t element_size(const std::string& storage_type) {
  if (storage_type == "FloatStorage") return 4;
  if (storage_type == "DoubleStorage") return 8;
  return 0;
}

class Importer {
 public:
  explicit Importer(const std::filesystem::path& path) : context_(path.string()) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail("cannot open for reading");
    bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) fail("read error");
    hooks_.reduce = [this](const Value& callable, const Value& args) {
      return reduce(callable, args);
    };
    hooks_.persistent_load = [this](const Value& pid) { return persistent_load(pid); };
  }

  std::vector<StateDictTensor> run() {
    if (bytes_.size() >= 4 && bytes_[0] == 'P' && bytes_[1] == 'K' && bytes_[2] == 3 &&
        bytes_[3] == 4) {
      fail(
          "is a zip-format torch.save archive (PyTorch >= 1.6); only the legacy format is "
          "supported (re-save with _use_new_zipfile_serialization=False)");
    }
    if (bytes_.size() < 2 || bytes_[0] != 0x80 || bytes_[1] != 0x02) {
      fail("not a legacy torch.save file (does not start with a protocol-2 pickle)");
    }
    std::size_t pos = 0;
    const ValuePtr magic = next(pos);
    if (magic->kind != Kind::big_integer || magic->text.size() != sizeof kTorchMagic ||
        std::memcmp(magic->text.data(), kTorchMagic, sizeof kTorchMagic) != 0) {
      fail("bad magic number (not a torch.save file)");
    }
    const ValuePtr version = next(pos);
    if (version->kind != Kind::integer || version->integer != kProtocolVersion) {
      fail("unsupported torch.save protocol version (expected 1001)");
    }
    const ValuePtr sys_info = next(pos);
    check_sys_info(*sys_info);
    const ValuePtr object = next(pos);
    const ValuePtr keys = next(pos);
    if (keys->kind != Kind::list) fail("storage key list is not a list");

    std::map<std::string, std::vector<float>> storages;
    for (const ValuePtr& key : keys->items) {
      if (key->kind != Kind::string) fail("storage key is not a string");
      pos = read_storage(key->text, pos, storages);
    }
    if (pos != bytes_.size()) {
      fail(std::to_string(bytes_.size() - pos) + " unexpected bytes after the last storage");
    }
    return collect(*object, storages);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw ModelError(context_ + ": " + what);
  }

  ValuePtr next(std::size_t& pos) {
    const pickle::Result r = pickle::unpickle(bytes_, pos, hooks_, context_);
    pos = r.end;
    return r.value;
  }

  void check_sys_info(const Value& info) const {
    if (info.kind != Kind::dict) fail("sys_info is not a dict");
    for (const auto& [key, value] : info.entries) {
      if (key->kind == Kind::string && key->text == "little_endian" &&
          !(value->kind == Kind::boolean && value->boolean)) {
        fail("was written on a big-endian machine (not supported)");
      }
    }
  }

  static std::vector<std::int64_t> int_tuple(const Value& v, bool& ok) {
    std::vector<std::int64_t> out;
    ok = v.kind == Kind::tuple;
    if (!ok) return out;
    for (const auto& item : v.items) {
      if (item->kind != Kind::integer) {
        ok = false;
        return out;
      }
      out.push_back(item->integer);
    }
    return out;
  }

  ValuePtr reduce(const Value& callable, const Value& args) {
    const std::string what = callable.module + "." + callable.name;
    if (what == "collections.OrderedDict") {
      if (!args.items.empty()) fail("OrderedDict with constructor arguments is not supported");
      auto d = std::make_shared<Value>();
      d->kind = Kind::dict;
      return d;
    }
    if (what == "torch._utils._rebuild_tensor_v2" || what == "torch._utils._rebuild_tensor") {
      // (storage, storage_offset, size, stride[, requires_grad, backward_hooks[, metadata]])
      if (args.items.size() < 4)
        fail(what + " with " + std::to_string(args.items.size()) + " arguments");
      const Value& storage = *args.items[0];
      if (storage.kind != Kind::opaque || storage.payload.type() != typeid(StorageRef)) {
        fail(what + ": first argument is not a storage");
      }
      TensorRef t;
      t.storage = std::any_cast<StorageRef>(storage.payload);
      bool ok_size = false;
      bool ok_stride = false;
      t.size = int_tuple(*args.items[2], ok_size);
      t.stride = int_tuple(*args.items[3], ok_stride);
      if (args.items[1]->kind != Kind::integer || !ok_size || !ok_stride ||
          t.size.size() != t.stride.size()) {
        fail(what + ": malformed offset, size or stride");
      }
      t.offset = args.items[1]->integer;
      auto v = std::make_shared<Value>();
      v->kind = Kind::opaque;
      v->payload = std::move(t);
      return v;
    }
    if (what == "torch._utils._rebuild_parameter" && !args.items.empty()) {
      return args.items[0];  // (data, requires_grad, backward_hooks): the tensor itself
    }
    fail("unsupported Python global " + what +
         " (this reader handles state_dicts of tensors, not pickled modules)");
  }

  ValuePtr persistent_load(const Value& pid) {
    // ('storage', storage_type, root_key, location, numel, view_metadata)
    if (pid.kind != Kind::tuple || pid.items.size() != 6 || pid.items[0]->kind != Kind::string ||
        pid.items[0]->text != "storage") {
      fail("unsupported persistent id (expected a ('storage', ...) tuple of 6)");
    }
    const Value& type = *pid.items[1];
    const Value& key = *pid.items[2];
    const Value& numel = *pid.items[4];
    if (type.kind != Kind::global || type.module != "torch" || key.kind != Kind::string ||
        numel.kind != Kind::integer || numel.integer < 0) {
      fail("malformed storage persistent id");
    }
    if (pid.items[5]->kind != Kind::none) {
      fail("storage " + key.text + " is a view of another storage (not supported)");
    }
    if (element_size(type.name) == 0) {
      fail("storage " + key.text + " has unsupported type torch." + type.name +
           " (expected FloatStorage or DoubleStorage)");
    }
    StorageRef ref{key.text, type.name, numel.integer};
    if (const auto it = storage_types_.find(ref.key); it != storage_types_.end()) {
      if (it->second.type != ref.type || it->second.numel != ref.numel) {
        fail("storage " + ref.key + " is declared twice with different types or sizes");
      }
    }
    storage_types_[ref.key] = ref;
    auto v = std::make_shared<Value>();
    v->kind = Kind::opaque;
    v->payload = std::move(ref);
    return v;
  }

  std::size_t read_storage(const std::string& key, std::size_t pos,
                           std::map<std::string, std::vector<float>>& storages) {
    const auto it = storage_types_.find(key);
    if (it == storage_types_.end()) fail("storage " + key + " is listed but used by no tensor");
    if (storages.count(key) != 0) fail("storage " + key + " is listed twice");
    const StorageRef& ref = it->second;
    if (bytes_.size() - pos < 8) fail("truncated (no element count for storage " + key + ")");
    std::uint64_t count = 0;
    for (int i = 0; i < 8; ++i)
      count |= std::uint64_t{bytes_[pos + static_cast<std::size_t>(i)]} << (8 * i);
    pos += 8;
    if (count != static_cast<std::uint64_t>(ref.numel)) {
      fail("storage " + key + " holds " + std::to_string(count) + " elements, its header says " +
           std::to_string(ref.numel));
    }
    const std::size_t size = element_size(ref.type);
    if ((bytes_.size() - pos) / size < count) {
      fail("truncated (storage " + key + " needs " + std::to_string(count * size) + " bytes, " +
           std::to_string(bytes_.size() - pos) + " left)");
    }
    std::vector<float>& out = storages[key];
    out.resize(static_cast<std::size_t>(count));
    const unsigned char* src = bytes_.data() + pos;
    if (size == 4) {
      if (!out.empty()) std::memcpy(out.data(), src, out.size() * 4);
    } else {
      for (std::size_t i = 0; i < out.size(); ++i) {
        double d;
        std::memcpy(&d, src + i * 8, 8);
        out[i] = static_cast<float>(d);
      }
    }
    return pos + static_cast<std::size_t>(count) * size;
  }

  std::vector<StateDictTensor> collect(const Value& object,
                                       const std::map<std::string, std::vector<float>>& storages) {
    if (object.kind != Kind::dict) {
      fail(std::string("holds a ") + pickle::kind_name(object.kind) +
           ", expected a state_dict (OrderedDict of tensors)");
    }
    std::vector<StateDictTensor> tensors;
    for (const auto& [key, value] : object.entries) {
      if (key->kind != Kind::string) fail("state_dict key is not a string");
      const std::string& name = key->text;
      if (value->kind != Kind::opaque || value->payload.type() != typeid(TensorRef)) {
        fail("state_dict entry " + name + " is not a tensor");
      }
      const auto& t = std::any_cast<const TensorRef&>(value->payload);
      StateDictTensor out;
      out.name = name;
      out.shape = t.size;
      std::int64_t numel = 1;
      std::int64_t expected_stride = 1;
      for (std::size_t d = t.size.size(); d-- > 0;) {
        if (t.size[d] < 0) fail("tensor " + name + " has a negative dimension");
        if (t.size[d] != 1 && t.stride[d] != expected_stride) {
          fail("tensor " + name + " is not contiguous (size " + shape_to_string(t.size) +
               ", stride " + shape_to_string(t.stride) + ")");
        }
        // Sizes come from the file: a product past int64 is refused, not wrapped.
        if (__builtin_mul_overflow(expected_stride, t.size[d], &expected_stride) ||
            __builtin_mul_overflow(numel, t.size[d], &numel)) {
          fail("tensor " + name + " has more elements than can be counted (size " +
               shape_to_string(t.size) + ")");
        }
      }
      const auto found = storages.find(t.storage.key);
      if (found == storages.end()) {
        fail("tensor " + name + " uses storage " + t.storage.key +
             ", which the file's storage list does not hold");
      }
      const std::vector<float>& storage = found->second;
      if (t.offset < 0 || numel > static_cast<std::int64_t>(storage.size()) ||
          t.offset > static_cast<std::int64_t>(storage.size()) - numel) {
        fail("tensor " + name + " (offset " + std::to_string(t.offset) + ", " +
             std::to_string(numel) + " elements) lies outside its storage of " +
             std::to_string(storage.size()));
      }
      const auto begin = storage.begin() + static_cast<std::ptrdiff_t>(t.offset);
      out.data.assign(begin, begin + static_cast<std::ptrdiff_t>(numel));
      tensors.push_back(std::move(out));
    }
    return tensors;
  }

  std::string context_;
  std::vector<unsigned char> bytes_;
  pickle::Hooks hooks_;
  std::map<std::string, StorageRef> storage_types_;
};

}  // namespace

std::vector<StateDictTensor> read_torch_legacy_state_dict(const std::filesystem::path& path) {
  return Importer(path).run();
}

NetworkModel import_torch_legacy(const std::filesystem::path& path,
                                 std::optional<Architecture> expected) {
  return model_from_state_dict(read_torch_legacy_state_dict(path), expected,
                               path.string() + " (PyTorch legacy state_dict)");
}

}  // namespace ggcnn
