#include "skateproof/cli/file_kind.hpp"

#include "skateproof/io/error.hpp"
#include "skateproof/io/toml_check.hpp"

namespace skateproof::cli {
namespace {

struct KindName {
  const char* name;
  const char* anchor;
};

KindName name_of(FileKind k) {
  switch (k) {
    case FileKind::kParams:
      return {"parameter set", "parameter-set"};
    case FileKind::kScenario:
      return {"scenario", "scenario"};
    case FileKind::kCampaign:
      return {"campaign", "campaign"};
    case FileKind::kReference:
      return {"reference chart", "reference-chart"};
    case FileKind::kController:
      return {"controller", "controller"};
    case FileKind::kBounds:
      return {"bounds reference", "bounds-reference"};
    case FileKind::kGrid:
      return {"grid", "grid"};
    case FileKind::kSlice:
      return {"slice", "slice"};
    case FileKind::kUnknown:
      break;
  }
  return {"file", ""};
}

}  // namespace

FileKind toml_kind(const std::string& path) {
  toml::table t;
  try {
    t = tomlcheck::parse(path);
  } catch (const InputError&) {
    return FileKind::kUnknown;  // the reader names the problem
  }
  const auto table = [&t](const char* k) { return t.get(k) && t.get(k)->is_table(); };
  if (t.get("runs") || t.get("seed")) return FileKind::kCampaign;
  if (t.get("piece") && t.get("piece")->is_array()) return FileKind::kReference;
  if (table("reference_class")) return FileKind::kBounds;
  if (table("grid")) return FileKind::kGrid;
  if (table("slice")) return FileKind::kSlice;
  if (table("transverse")) return FileKind::kParams;
  if (t.get("params") && t.get("reference") && table("initial")) return FileKind::kScenario;
  if (table("control")) return FileKind::kController;
  return FileKind::kUnknown;
}

void expect_kind(const std::string& path, FileKind wanted) {
  const FileKind k = toml_kind(path);
  if (k == FileKind::kUnknown || k == wanted) return;
  const KindName is = name_of(k), want = name_of(wanted);
  throw InputError(path + ": (file): this is a " + is.name + " (docs/formats.md#" + is.anchor +
                   "), not a " + want.name + " (docs/formats.md#" + want.anchor + ")");
}

}  // namespace skateproof::cli
