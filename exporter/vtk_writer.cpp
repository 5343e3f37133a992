// exporter/vtk_writer.cpp — .vtu (raw appended binary, or zlib blocks) and .pvd.
#include "exporter/vtk_writer.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <deque>
#include <sstream>
#include <stdexcept>

#include "exporter/atomic_file.hpp"
#include "exporter/report.hpp"  // html_escape: the same escaping serves XML attributes

namespace rf::exporter {
namespace {

std::size_t type_size(const std::string& t) {
  if (t == "Float32" || t == "Int32") return 4;
  if (t == "Float64" || t == "Int64" || t == "UInt64") return 8;
  if (t == "UInt8") return 1;
  throw std::invalid_argument("unknown VTK data type " + t);
}


struct Block {
  const void* data;
  std::uint64_t bytes;
  const std::string* encoded = nullptr;  // zlib mode: the whole appended array (header and blocks)
};

constexpr std::uint64_t kZlibBlock = 1u << 20;

}  // namespace

void append_zlib_blocks(std::string& out, const void* data, std::uint64_t bytes, int level) {
  const std::uint64_t n_blocks = (bytes + kZlibBlock - 1) / kZlibBlock;
  // Header {blocks, block size, last block size, compressed sizes...}, patched in place once the sizes are known.
  const std::size_t header_at = out.size();
  std::vector<std::uint64_t> header = {n_blocks, kZlibBlock, bytes % kZlibBlock};
  header.resize(3 + n_blocks);
  out.resize(header_at + header.size() * sizeof(std::uint64_t));
  const uLong bound = compressBound(static_cast<uLong>(kZlibBlock));
  for (std::uint64_t b = 0; b < n_blocks; ++b) {
    const std::uint64_t len = std::min(kZlibBlock, bytes - b * kZlibBlock);
    const std::size_t at = out.size();
    out.resize(at + bound);  // compressed straight into the output: no block buffer, no second copy
    uLongf out_len = bound;
    if (compress2(reinterpret_cast<Bytef*>(&out[at]), &out_len, static_cast<const Bytef*>(data) + b * kZlibBlock,
                  static_cast<uLong>(len), level) != Z_OK)
      throw std::runtime_error("zlib could not compress a VTK array");
    out.resize(at + out_len);
    header[3 + b] = out_len;
  }
  std::memcpy(&out[header_at], header.data(), header.size() * sizeof(std::uint64_t));
}

std::string zlib_blocks(const void* data, std::uint64_t bytes, int level) {
  std::string out;
  append_zlib_blocks(out, data, bytes, level);
  return out;
}

void write_vtu(const std::filesystem::path& path, const VtuPiece& pc) {
  std::vector<Block> blocks;
  // zlib mode: the arrays encoded here go to buffers kept from call to call. A series writes the same sizes
  // every frame, and fresh multi-megabyte buffers cost a page fault per 4 kB (a fifth of the export's time).
  thread_local std::deque<std::string> encoded_here;  // a deque: growing it keeps the earlier strings in place
  std::size_t n_encoded = 0;
  std::uint64_t offset = 0;
  std::ostringstream xml;
  auto array = [&](const VtuArray& a, const std::string& indent) {
    const std::uint64_t bytes = static_cast<std::uint64_t>(a.count) * a.components * type_size(a.type);
    Block block{a.data, bytes, nullptr};
    if (pc.zlib) {
      if (a.zlib) {
        block.encoded = a.zlib;
      } else {
        if (encoded_here.size() <= n_encoded) encoded_here.resize(n_encoded + 1);
        std::string& buffer = encoded_here[n_encoded++];
        buffer.clear();  // keeps its capacity
        append_zlib_blocks(buffer, a.data, bytes, 0);
        block.encoded = &buffer;
      }
    }
    const std::uint64_t stored = !pc.zlib ? sizeof(std::uint64_t) + bytes : block.encoded->size();
    xml << indent << "<DataArray type=\"" << a.type << "\" Name=\"" << html_escape(a.name) << "\" NumberOfComponents=\""
        << a.components << "\"";
    for (std::size_t k = 0; k < a.component_names.size(); ++k)
      xml << " ComponentName" << k << "=\"" << html_escape(a.component_names[k]) << "\"";
    xml << " format=\"appended\" offset=\"" << offset << "\"/>\n";
    blocks.push_back(std::move(block));
    offset += stored;
  };
  xml << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\""
      << (pc.zlib ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n  <UnstructuredGrid>\n";
  if (!pc.field_data.empty()) {
    xml << "    <FieldData>\n";
    xml.precision(17);
    for (const auto& [name, value] : pc.field_data)
      xml << "      <DataArray type=\"Float64\" Name=\"" << html_escape(name)
          << "\" NumberOfTuples=\"1\" format=\"ascii\">" << value << "</DataArray>\n";
    xml << "    </FieldData>\n";
  }
  xml << "    <Piece NumberOfPoints=\"" << pc.n_points << "\" NumberOfCells=\"" << pc.n_cells << "\">\n";
  xml << "      <PointData>\n";
  for (const auto& a : pc.point_data) array(a, "        ");
  xml << "      </PointData>\n      <CellData>\n";
  for (const auto& a : pc.cell_data) array(a, "        ");
  xml << "      </CellData>\n      <Points>\n";
  array({"Points", "Float32", 3, pc.points, pc.n_points, {}}, "        ");
  xml << "      </Points>\n      <Cells>\n";
  const std::size_t n_conn = pc.n_cells ? static_cast<std::size_t>(pc.offsets[pc.n_cells - 1]) : 0;
  array({"connectivity", "Int32", 1, pc.connectivity, n_conn, {}, pc.connectivity_zlib}, "        ");
  array({"offsets", "Int32", 1, pc.offsets, pc.n_cells, {}, pc.offsets_zlib}, "        ");
  array({"types", "UInt8", 1, pc.types, pc.n_cells, {}, pc.types_zlib}, "        ");
  xml << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";

  AtomicFile f(path);
  std::ostream& os = f.stream();
  const std::string head = xml.str();
  os.write(head.data(), static_cast<std::streamsize>(head.size()));
  for (const Block& b : blocks) {
    if (b.encoded) {
      os.write(b.encoded->data(), static_cast<std::streamsize>(b.encoded->size()));
    } else {
      os.write(reinterpret_cast<const char*>(&b.bytes), sizeof(b.bytes));  // x86-64 and aarch64: little-endian
      if (b.bytes) os.write(static_cast<const char*>(b.data), static_cast<std::streamsize>(b.bytes));
    }
  }
  os << "\n  </AppendedData>\n</VTKFile>\n";
  f.commit();
}

void write_pvd(const std::filesystem::path& path, const std::vector<std::pair<double, std::string>>& entries) {
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       "  <Collection>\n";
  for (const auto& [t, file] : entries)
    x << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << html_escape(file) << "\"/>\n";
  x << "  </Collection>\n</VTKFile>\n";
  write_file_atomically(path, x.str());
}

}  // namespace rf::exporter
