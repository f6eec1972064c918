// The scene meshes of a run's 3-D replays, stored once per run folder: each distinct
// mesh is evidence/meshes/HASH.json ({"v": [x, y, z, ...], "f": [i, j, k, ...]}, metres),
// HASH being 16 hex digits of FNV-1a 64 over that text. An evidence file names its
// meshes by hash (its replay's "meshes": {HASH: "meshes/HASH.json"}, relative to the
// evidence file), so attempts that see the same table, arm and objects share the files.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace ggtwin::sim {

// The name a mesh file's text is stored under.
std::string mesh_content_hash(std::string_view text);

// "meshes/HASH.json": where a mesh lies, relative to the evidence files' folder.
std::string mesh_file_name(const std::string& hash);

// Writes EVIDENCE_DIR/meshes/HASH.json unless it is there: the temp-and-rename write
// makes it safe for attempts finishing at once on several threads (the same hash is
// the same text, so whichever rename lands last changes nothing).
void store_mesh_once(const std::filesystem::path& evidence_dir, const std::string& hash,
                     const std::string& text);

// The meshes an evidence file's replay names, {HASH: {"v", "f"}}, read from the files
// beside it; evidence written before meshes were stored once holds them inline, and
// those are returned as they are. InputError naming a mesh file that is missing,
// unreadable, or whose text does not match its name.
nlohmann::json read_replay_meshes(const std::filesystem::path& evidence_file,
                                  const nlohmann::json& evidence);

// Copies an evidence file to `to`, and each mesh file it names that `to`'s folder
// lacks (shard merges, runs that adopt a baseline's attempts).
void copy_evidence_file(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace ggtwin::sim
