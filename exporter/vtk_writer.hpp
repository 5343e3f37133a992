// exporter/vtk_writer.hpp — ParaView series: VTK XML UnstructuredGrid (.vtu) files and .pvd collections.
//
// Written by hand rather than through VTK: linking VTK (Debian's libvtk9-dev pulls in Qt, MPI and ~1 GB
// of dependencies) for two small, stable XML formats would dwarf rodforge itself. The files use raw
// appended binary data (little-endian, UInt64 block headers), the fastest form VTK reads, or for the large
// surface series zlib blocks (VtuPiece::zlib) so that arrays equal in every frame are written compressed
// once and copied, and the rest stored as they are (deflate level 0, a copy); the tests read
// every .vtu, and every file a .pvd lists, back with VTK's vtkXMLUnstructuredGridReader (python3-vtk9).
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace rf::exporter {

/// One data array of a piece: `count` tuples of `components` values of `type` ("Float32", "Float64",
/// "Int32", "Int64", "UInt8"), contiguous at `data` (not owned).
struct VtuArray {
  std::string name;
  std::string type = "Float32";
  int components = 1;
  const void* data = nullptr;
  std::size_t count = 0;
  std::vector<std::string> component_names;  // optional, shown by ParaView
  const std::string* zlib = nullptr;          // with VtuPiece::zlib: the array already in zlib_blocks() form
};

/// An unstructured grid: points (Float32 xyz), cells by connectivity/offsets (Int32) and VTK cell types.
struct VtuPiece {
  std::size_t n_points = 0;
  const float* points = nullptr;              // 3 n_points
  std::size_t n_cells = 0;
  const std::int32_t* connectivity = nullptr; // offsets[n_cells - 1] entries
  const std::int32_t* offsets = nullptr;      // (n_cells) end of each cell in connectivity
  const std::uint8_t* types = nullptr;        // (n_cells) VTK_LINE = 3, VTK_TRIANGLE = 5
  std::vector<VtuArray> point_data, cell_data;
  std::vector<std::pair<std::string, double>> field_data;  // e.g. TimeValue
  /// compressor="vtkZLibDataCompressor": every array in zlib blocks, taken from its `zlib` bytes when given
  /// (connectivity_zlib etc. for the cells), else stored uncompressed (level 0) from `data`.
  bool zlib = false;
  const std::string *connectivity_zlib = nullptr, *offsets_zlib = nullptr, *types_zlib = nullptr;
};

/// `bytes` bytes at `data` as VTK's zlib-compressed appended array: UInt64 header (block count, block size,
/// size of a partial last block, compressed size of each block) and the zlib streams; level 0..9.
std::string zlib_blocks(const void* data, std::uint64_t bytes, int level);
/// The same, appended to `out` (whose capacity a caller can keep from frame to frame).
void append_zlib_blocks(std::string& out, const void* data, std::uint64_t bytes, int level);

/// Writes a .vtu file atomically. Throws OutputError.
void write_vtu(const std::filesystem::path& path, const VtuPiece& piece);

/// Writes a .pvd collection: (time, file relative to the .pvd's folder) per entry. Throws OutputError.
void write_pvd(const std::filesystem::path& path, const std::vector<std::pair<double, std::string>>& entries);

}  // namespace rf::exporter
