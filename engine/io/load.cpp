// The loader front: checks the file, sniffs its content, and only then hands it to the reader
// its extension names, so a wrong extension or binary garbage gets a clear message instead of a
// reader's confusing one (SPEC §8).
#include "engine/io/load.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"
#include "engine/io/file_bytes.h"
#include "engine/io/gltf_reader.h"
#include "engine/io/inventor_reader.h"
#include "engine/io/obj_reader.h"
#include "engine/io/placed_obj.h"
#include "engine/io/raw_assembly.h"
#include "engine/io/step_reader.h"

namespace dismantle {
namespace {

enum class Content { Glb, Json, Inventor, Vrml, Step, Iges, Text, Binary };

const char* describe(Content c) {
  switch (c) {
    case Content::Glb: return "binary glTF (GLB)";
    case Content::Json: return "JSON (glTF)";
    case Content::Inventor: return "Open Inventor";
    case Content::Vrml: return "VRML";
    case Content::Step: return "STEP (ISO 10303-21)";
    case Content::Iges: return "IGES";
    case Content::Text: return "plain text (OBJ?)";
    case Content::Binary: return "binary data";
  }
  return "unknown";
}

Content sniff(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.compare(0, 4, "glTF") == 0) return Content::Glb;
  if (head.compare(0, 9, "#Inventor") == 0) return Content::Inventor;
  if (head.compare(0, 5, "#VRML") == 0) return Content::Vrml;
  if (!looksLikeText(head)) return Content::Binary;
  if (looksLikeStep(head)) return Content::Step;
  if (looksLikeIges(head)) return Content::Iges;
  std::size_t i = head.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  if (i < head.size() && head[i] == '{') return Content::Json;
  return Content::Text;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

[[noreturn]] void wrongContent(const std::string& path, const std::string& ext, Content c, const char* expected) {
  throw InputError(path, "the extension '" + ext + "' says " + expected + ", but the content is " + describe(c) +
                             " (wrong extension, or a damaged file)");
}

}  // namespace

std::string Tessellation::problem() const {
  if (!(deflection > 0 && deflection <= 0.1))
    return "the tessellation deflection must be in (0, 0.1] (a fraction of each shape's size)";
  if (!(angle > 0 && angle <= 1.5)) return "the tessellation angle must be in (0, 1.5] radians";
  return "";
}

bool isTessellatedFormat(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".stp" || ext == ".step" || ext == ".igs" || ext == ".iges";
}

RawAssembly readRawAssembly(const std::string& path, const LoadOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "no such file");
  if (fs::is_directory(path, ec)) throw InputError(path, "is a directory, not a model file");
  if (fs::file_size(path, ec) == 0) throw InputError(path, "file is empty");
  const std::string ext = lowerExtension(path);
  if (options.task) {
    options.task->throwIfCancelled();
    options.task->progress(0.0, "reading");
  }
  const Content content = sniff(path);
  RawAssembly read;
  std::vector<std::string>& warnings = read.warnings;
  std::vector<RawPart>& raw = read.parts;
  std::string& format = read.format;
  if (ext == ".obj") {
    if (content != Content::Text) wrongContent(path, ext, content, "OBJ (text)");
    raw = readObjParts(path, options, &warnings);
    format = "obj";
  } else if (ext == ".gltf" || ext == ".glb") {
    if (content != Content::Json && content != Content::Glb) wrongContent(path, ext, content, "glTF");
    format = content == Content::Glb ? "glb" : "gltf";
    if (ext.substr(1) != format)
      warnings.push_back("the extension is '" + ext + "' but the content is " + describe(content));
    raw = readGltfParts(path, options, &warnings);
  } else if (ext == ".iv" || ext == ".wrl" || ext == ".vrml") {
    if (content != Content::Inventor && content != Content::Vrml) wrongContent(path, ext, content, "Open Inventor / VRML");
    format = content == Content::Inventor ? "iv" : "wrl";
    raw = readInventorParts(path, options, &warnings);
  } else if (ext == ".json") {
    if (content != Content::Json) wrongContent(path, ext, content, "JSON");
    raw = readPlacedObjParts(path, options, &warnings);
    format = "obj+json";
  } else if (ext == ".stp" || ext == ".step") {
    if (content != Content::Step) wrongContent(path, ext, content, "STEP (a text file starting with 'ISO-10303-21;')");
    raw = readStepParts(path, options, &warnings);
    format = "step";
  } else if (ext == ".igs" || ext == ".iges") {
    if (content != Content::Iges) wrongContent(path, ext, content, "IGES (80-column records)");
    raw = readIgesParts(path, options, &warnings);
    format = "iges";
  } else {
    throw InputError(
        path, "unsupported file type '" + ext +
                  "' (expected .iv, .wrl, .obj, .gltf, .glb, .stp, .step, .igs, .iges or a .json of placed OBJ parts)");
  }
  if (raw.size() > options.maxParts)
    throw InputError(path, std::to_string(raw.size()) + " parts exceed the limit of " + std::to_string(options.maxParts));
  return read;
}

Assembly assembleRawAssembly(RawAssembly raw, const std::string& path, const LoadOptions& options) {
  Assembly as = buildAssembly(std::move(raw.parts), path, raw.format);
  as.warnings.insert(as.warnings.begin(), raw.warnings.begin(), raw.warnings.end());
  if (options.task) options.task->progress(1.0, "assembling parts");
  return as;
}

Assembly loadAssembly(const std::string& path, const LoadOptions& options) {
  return assembleRawAssembly(readRawAssembly(path, options), path, options);
}

}  // namespace dismantle
