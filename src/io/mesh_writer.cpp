// Output format selection and atomic file writing (temporary file + rename).
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "quadsplit/errors.hpp"
#include "quadsplit/io.hpp"

namespace quadsplit {
namespace {

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string folder_of(const std::string& path) {
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return folder.empty() ? "." : folder;
}

/// Create a new, empty file "<path>.tmp-XXXXXX" that did not exist before and return its name.
std::string create_temporary_beside(const std::string& path) {
  static constexpr char alphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  thread_local std::mt19937 random{std::random_device{}()};
  std::uniform_int_distribution<std::size_t> pick(0, sizeof alphabet - 2);
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = path + ".tmp-";
    for (int i = 0; i < 6; ++i) name += alphabet[pick(random)];
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return name;
    }
    if (errno == EEXIST) continue;
    if (errno == ENOENT) throw OutputError("cannot write: folder '" + folder_of(path) + "' does not exist", path);
    throw OutputError(std::string("cannot create a file in folder '") + folder_of(path) + "': " + std::strerror(errno),
                      path);
  }
  throw OutputError("cannot create a temporary file beside it", path);
}

}  // namespace

MeshFormat format_from_path(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  const std::string lower = lowercase(extension);
  if (lower == ".msh") return MeshFormat::Msh41;
  if (lower == ".vtu") return MeshFormat::Vtu;
  if (lower == ".svg") return MeshFormat::Svg;
  if (lower == ".vtk") return MeshFormat::VtkLegacy;
  if (lower == ".inp") return MeshFormat::Abaqus;
  if (lower == ".png") return MeshFormat::Png;
  throw InputError("unknown output extension '" + extension + "' of '" + path +
                       "': use .msh, .vtu, .vtk, .inp, .svg or .png",
                   "");
}

namespace {
struct FormatName {
  MeshFormat format;
  const char* name;
};
constexpr FormatName format_names[] = {
    {MeshFormat::Msh41, "msh41"},      {MeshFormat::Msh41Binary, "msh41b"}, {MeshFormat::Msh22, "msh22"},
    {MeshFormat::Vtu, "vtu"},          {MeshFormat::VtkLegacy, "vtk"},      {MeshFormat::Abaqus, "inp"},
    {MeshFormat::Svg, "svg"},          {MeshFormat::Png, "png"},            {MeshFormat::VtuInline, "vtu-inline"},
    {MeshFormat::VtkLegacyBinary, "vtk-binary"},
};
}  // namespace

MeshFormat format_from_name(const std::string& name) {
  const std::string lower = lowercase(name);
  for (const FormatName& f : format_names) {
    if (lower == f.name) return f.format;
  }
  throw InputError(
      "unknown format '" + name + "': use msh41, msh41b, msh22, vtu, vtu-inline, vtk, vtk-binary, inp, svg or png", "");
}

const char* format_name(MeshFormat format) {
  for (const FormatName& f : format_names) {
    if (f.format == format) return f.name;
  }
  return "unknown";
}

AbaqusElement abaqus_element_from_name(const std::string& name) {
  const std::string lower = lowercase(name);
  if (lower == "cps4") return AbaqusElement::CPS4;
  if (lower == "cpe4") return AbaqusElement::CPE4;
  if (lower == "cax4") return AbaqusElement::CAX4;
  if (lower == "s4r") return AbaqusElement::S4R;
  throw InputError("unknown Abaqus element '" + name + "': use CPS4, CPE4, CAX4 or S4R", "");
}

void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string temporary = create_temporary_beside(path);
  try {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) throw OutputError("cannot open temporary file '" + temporary + "'", path);
    try {
      write(file);
    } catch (const OutputError& e) {
      throw OutputError(e.message(), path);
    }
    file.close();
    if (!file) throw OutputError("writing failed", path);
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
      throw OutputError("cannot rename '" + temporary + "' to it: " + std::strerror(errno), path);
    }
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
}

void write_mesh(const QuadMesh& mesh, const std::string& path, MeshFormat format) {
  write_mesh(mesh, path, format, WriteOptions{});
}

void write_mesh(const QuadMesh& mesh, const std::string& path, MeshFormat format, const WriteOptions& options) {
  write_file_atomic(path, [&](std::ostream& out) {
    switch (format) {
      case MeshFormat::Msh41: write_msh41(mesh, out, options.threads); return;
      case MeshFormat::Vtu: write_vtu(mesh, out); return;
      case MeshFormat::Svg: write_svg(mesh, out, options.picture); return;
      case MeshFormat::Msh41Binary: write_msh41_binary(mesh, out); return;
      case MeshFormat::Msh22: write_msh22(mesh, out, options.threads); return;
      case MeshFormat::VtkLegacy: write_vtk_legacy(mesh, out); return;
      case MeshFormat::Abaqus: write_abaqus(mesh, out, options.abaqus_element); return;
      case MeshFormat::Png: write_png(mesh, out, options.picture); return;
      case MeshFormat::VtuInline: write_vtu_inline(mesh, out); return;
      case MeshFormat::VtkLegacyBinary: write_vtk_legacy_binary(mesh, out); return;
    }
    throw OutputError("unknown output format", "");
  });
}

}  // namespace quadsplit
