#include "cpu/twins/twin_registry.h"

#include <array>
#include <filesystem>

#include "cpu/twins/twins.h"

namespace sheen::cpu {
namespace {

std::string file_name(std::string_view file) {
  return std::filesystem::path(file).filename().string();
}

}  // namespace

const VertexTwin* find_vertex_twin(std::string_view file) {
  return file_name(file) == kTorusVert.file ? &kTorusVert : nullptr;
}

const FragmentTwin* find_fragment_twin(std::string_view file) {
  static const std::array<const FragmentTwin*, 10> twins = {
      &kRed00,      &kDecal01,   &kDiffuse02,    &kBumpDiffuse03,    &kSpecular04,
      &kDiffspec05, &kBumpLit06, &kReflection07, &kBumpReflection08, &kCombo09};
  const std::string name = file_name(file);
  for (const FragmentTwin* twin : twins) {
    if (name == twin->file) return twin;
  }
  return nullptr;
}

}  // namespace sheen::cpu
