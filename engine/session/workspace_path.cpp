#include "engine/session/workspace_path.h"

#include <filesystem>
#include <fstream>

namespace dismantle {

namespace {
// The first `bytes` of a file (fewer when it is shorter or cannot be read).
std::string fileHead(const std::string& path, std::size_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string head(bytes, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  return head;
}
// Placed-OBJ assemblies (engine/io/placed_obj.h) are .json too: only our own format tag makes
// a workspace. It is near the start of a workspace; 1 MiB covers any list written before it.
constexpr std::size_t kWorkspaceHead = 1u << 20;
bool workspaceHead(const std::string& head) { return head.find("\"dismantle-workspace\"") != std::string::npos || head.empty(); }
}  // namespace

bool isWorkspacePath(const std::string& path) {
  if (std::filesystem::path(path).extension() != ".json") return false;
  return workspaceHead(fileHead(path, kWorkspaceHead));
}

bool isOpenableJson(const std::string& path) {
  // A workspace or a placed-OBJ assembly (poses under "final_state" or "pose"); other JSON
  // (settings, instructions.json, dump-state) is not a model. One read of the file's start.
  const std::string head = fileHead(path, kWorkspaceHead);
  return workspaceHead(head) || head.find("\"final_state\"") != std::string::npos ||
         head.find("\"pose\"") != std::string::npos;
}

}  // namespace dismantle
