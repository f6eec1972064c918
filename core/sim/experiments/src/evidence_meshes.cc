#include "ggtwin/sim/evidence_meshes.h"

#include <cstdio>
#include <fstream>
#include <iterator>

#include "ggtwin/atomic_file.h"
#include "ggtwin/error.h"
#include "ggtwin/fnv1a.h"

namespace ggtwin::sim {
namespace {

using Json = nlohmann::json;

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": missing (an evidence file names it)");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The replay's {id: relative path} entries; empty for evidence without a replay.
const Json& mesh_entries(const Json& evidence) {
  static const Json kNone = Json::object();
  if (!evidence.is_object() || !evidence.contains("replay")) return kNone;
  const Json& replay = evidence["replay"];
  if (!replay.is_object() || !replay.contains("meshes") || !replay["meshes"].is_object())
    return kNone;
  return replay["meshes"];
}

}  // namespace

std::string mesh_content_hash(std::string_view text) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a_64(text)));
  return hex;
}

std::string mesh_file_name(const std::string& hash) { return "meshes/" + hash + ".json"; }

void store_mesh_once(const std::filesystem::path& evidence_dir, const std::string& hash,
                     const std::string& text) {
  const std::filesystem::path file = evidence_dir / mesh_file_name(hash);
  if (std::filesystem::exists(file)) return;
  std::filesystem::create_directories(file.parent_path());
  write_text_atomically(file, text);
}

Json read_replay_meshes(const std::filesystem::path& evidence_file, const Json& evidence) {
  Json out = Json::object();
  for (const auto& [id, entry] : mesh_entries(evidence).items()) {
    if (entry.is_object()) {  // inline, as older evidence holds them
      out[id] = entry;
      continue;
    }
    if (entry != mesh_file_name(id))
      throw InputError(evidence_file.string() + ": mesh " + id + " is not at " +
                       mesh_file_name(id));
    const std::filesystem::path file = evidence_file.parent_path() / mesh_file_name(id);
    const std::string text = read_text(file);
    if (mesh_content_hash(text) != id)
      throw InputError(file.string() + ": its content does not match its name " + id);
    Json mesh = Json::parse(text, nullptr, false);
    if (mesh.is_discarded() || !mesh.is_object() || !mesh.contains("v") || !mesh.contains("f"))
      throw InputError(file.string() + ": not a mesh file");
    out[id] = std::move(mesh);
  }
  return out;
}

void copy_evidence_file(const std::filesystem::path& from, const std::filesystem::path& to) {
  copy_file_atomically(from, to);
  std::ifstream in(from);
  const Json evidence = Json::parse(in, nullptr, false);
  if (evidence.is_discarded()) return;  // copied as it is; its readers say what is wrong
  for (const auto& [id, entry] : mesh_entries(evidence).items()) {
    if (entry != mesh_file_name(id)) continue;  // inline, or not one of ours
    const std::filesystem::path source = from.parent_path() / mesh_file_name(id);
    const std::filesystem::path target = to.parent_path() / mesh_file_name(id);
    if (!std::filesystem::exists(target) && std::filesystem::exists(source))
      copy_file_atomically(source, target);
  }
}

}  // namespace ggtwin::sim
