// exporter/gltf_writer.cpp — glTF 2.0 JSON + binary buffer, static and morph-target animated.
#include "exporter/gltf_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>
#include <utility>
#include <nlohmann/json.hpp>

#include "exporter/atomic_file.hpp"

namespace rf::exporter {
namespace {

using nlohmann::json;
constexpr int kFloat = 5126, kUInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// A piece of the binary buffer: from memory, or a byte range of the temporary frame file.
struct Segment {
  const void* data = nullptr;
  std::uint64_t bytes = 0;
  std::int64_t file_offset = -1;
};

struct BufferBuilder {
  json views = json::array(), accessors = json::array();
  std::vector<Segment> segments;
  std::uint64_t size = 0;

  int view(Segment s, int target) {
    json v = {{"buffer", 0}, {"byteOffset", size}, {"byteLength", s.bytes}};
    if (target) v["target"] = target;
    views.push_back(v);
    segments.push_back(s);
    size += s.bytes;  // every piece is a multiple of 4 bytes: no padding needed
    return static_cast<int>(views.size()) - 1;
  }
  /// A view of bytes placed elsewhere in the buffer (the frames at its start), not a segment to write.
  int view_at(std::uint64_t offset, std::uint64_t bytes, int target) {
    json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (target) v["target"] = target;
    views.push_back(v);
    return static_cast<int>(views.size()) - 1;
  }
  int accessor(int view, int component, std::size_t count, const char* type, const json& min = nullptr,
               const json& max = nullptr) {
    json a = {{"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}};
    if (!min.is_null()) a["min"] = min;
    if (!max.is_null()) a["max"] = max;
    accessors.push_back(a);
    return static_cast<int>(accessors.size()) - 1;
  }
};

std::array<float, 6> bounds(const float* xyz, std::size_t n) {
  std::array<float, 6> b{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                         std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest(),
                         std::numeric_limits<float>::lowest(), std::numeric_limits<float>::lowest()};
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      b[k] = std::min(b[k], xyz[3 * i + k]);
      b[3 + k] = std::max(b[3 + k], xyz[3 * i + k]);
    }
  if (n == 0) b = {0, 0, 0, 0, 0, 0};
  return b;
}

json vec3(const std::array<float, 6>& b, int off) { return json::array({b[off], b[off + 1], b[off + 2]}); }

json base_document() {
  json doc;
  doc["asset"] = {{"version", "2.0"}, {"generator", "rodforge"}};
  doc["scene"] = 0;
  doc["materials"] = json::array({{{"name", "rodforge"},
                                   {"doubleSided", true},
                                   {"pbrMetallicRoughness",
                                    {{"baseColorFactor", {0.72, 0.74, 0.78, 1.0}}, {"metallicFactor", 0.1},
                                     {"roughnessFactor", 0.6}}}}});
  return doc;
}

const char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

void base64_append(std::string& out, const unsigned char* p, std::size_t n) {
  std::size_t i = 0;
  for (; i + 2 < n; i += 3) {
    const unsigned v = (p[i] << 16) | (p[i + 1] << 8) | p[i + 2];
    out += kBase64[v >> 18];
    out += kBase64[(v >> 12) & 63];
    out += kBase64[(v >> 6) & 63];
    out += kBase64[v & 63];
  }
  if (i < n) {
    unsigned v = p[i] << 16;
    if (i + 1 < n) v |= p[i + 1] << 8;
    out += kBase64[v >> 18];
    out += kBase64[(v >> 12) & 63];
    out += (i + 1 < n) ? kBase64[(v >> 6) & 63] : '=';
    out += '=';
  }
}

// Writes the GLB container: header, JSON chunk (space padded), BIN chunk (segments, zero padded).
void write_glb(const std::filesystem::path& path, const json& doc, const BufferBuilder& buf, std::istream* frames) {
  std::string js = doc.dump(-1, ' ', false, json::error_handler_t::replace);  // a file path may not be UTF-8
  while (js.size() % 4) js += ' ';
  const std::uint64_t bin = (buf.size + 3) / 4 * 4;
  const std::uint64_t total = 12 + 8 + js.size() + (bin ? 8 + bin : 0);
  if (total > std::numeric_limits<std::uint32_t>::max())
    throw OutputError("cannot write '" + path.string() + "': the GLB would exceed 4 GiB; store fewer frames");
  AtomicFile f(path);
  std::ostream& os = f.stream();
  auto u32 = [&](std::uint32_t v) { os.write(reinterpret_cast<const char*>(&v), 4); };
  u32(0x46546C67);  // "glTF"
  u32(2);
  u32(static_cast<std::uint32_t>(total));
  u32(static_cast<std::uint32_t>(js.size()));
  u32(0x4E4F534A);  // "JSON"
  os.write(js.data(), static_cast<std::streamsize>(js.size()));
  if (bin) {
    u32(static_cast<std::uint32_t>(bin));
    u32(0x004E4942);  // "BIN"
    std::vector<char> chunk(1 << 20);
    for (const Segment& s : buf.segments) {
      if (s.file_offset < 0) {
        os.write(static_cast<const char*>(s.data), static_cast<std::streamsize>(s.bytes));
        continue;
      }
      frames->clear();
      frames->seekg(s.file_offset);
      for (std::uint64_t left = s.bytes; left > 0;) {
        const auto n = static_cast<std::streamsize>(std::min<std::uint64_t>(left, chunk.size()));
        frames->read(chunk.data(), n);
        if (frames->gcount() != n) throw OutputError("cannot write '" + path.string() + "': temporary frame file truncated");
        os.write(chunk.data(), n);
        left -= static_cast<std::uint64_t>(n);
      }
    }
    for (std::uint64_t k = buf.size; k < bin; ++k) os.put('\0');
  }
  f.commit();
}

// Frames to keep of n: all, or max_frames (> 1) evenly spaced with the first and the last.
std::vector<std::size_t> frames_to_keep(std::size_t n, int max_frames) {
  std::vector<std::size_t> keep;
  const std::size_t m = max_frames > 1 ? static_cast<std::size_t>(max_frames) : n;
  if (n <= m) {
    for (std::size_t k = 0; k < n; ++k) keep.push_back(k);
  } else {
    for (std::size_t j = 0; j < m; ++j) keep.push_back(j * (n - 1) / (m - 1));
  }
  return keep;
}

// Completes the frame file `file` (at `tmp`) as the GLB: header and JSON into the `json_reserved` bytes
// reserved for it, the rest of the buffer after the frames (which end at `frames_end`), then renames it to
// `path`. False, with nothing written, when the JSON does not fit its reservation.
bool finish_in_place(std::fstream& file, const std::filesystem::path& tmp, const std::filesystem::path& path,
                     const json& doc, const BufferBuilder& buf, std::uint64_t json_reserved,
                     std::uint64_t frames_base, std::uint64_t frames_end) {
  std::string js = doc.dump(-1, ' ', false, json::error_handler_t::replace);  // a file path may not be UTF-8
  if (js.size() > json_reserved) return false;
  js.resize(json_reserved, ' ');  // JSON allows trailing spaces; the chunk must be padded with them anyway
  const std::uint64_t bin = (buf.size + 3) / 4 * 4;
  const std::uint64_t total = frames_base + bin;
  if (total > std::numeric_limits<std::uint32_t>::max())
    throw OutputError("cannot write '" + path.string() + "': the GLB would exceed 4 GiB; store fewer frames");
  file.clear();
  file.seekp(0);
  auto u32 = [&](std::uint32_t v) { file.write(reinterpret_cast<const char*>(&v), 4); };
  u32(0x46546C67);  // "glTF"
  u32(2);
  u32(static_cast<std::uint32_t>(total));
  u32(static_cast<std::uint32_t>(js.size()));
  u32(0x4E4F534A);  // "JSON"
  file.write(js.data(), static_cast<std::streamsize>(js.size()));
  u32(static_cast<std::uint32_t>(bin));
  u32(0x004E4942);  // "BIN"
  file.seekp(static_cast<std::streamoff>(frames_end));
  for (const Segment& sg : buf.segments)
    file.write(static_cast<const char*>(sg.data), static_cast<std::streamsize>(sg.bytes));
  for (std::uint64_t k = buf.size; k < bin; ++k) file.put('\0');
  file.close();
  if (file.fail()) throw OutputError("cannot write '" + tmp.string() + "': write failed (disk full?)");
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw OutputError("cannot write '" + path.string() + "': " + ec.message());
  return true;
}

}  // namespace

void write_gltf_meshes(const std::filesystem::path& path, const std::vector<GltfMesh>& meshes, bool binary) {
  json doc = base_document();
  BufferBuilder buf;
  json jm = json::array(), nodes = json::array(), roots = json::array();
  for (const GltfMesh& m : meshes) {
    const auto b = bounds(reinterpret_cast<const float*>(m.V->data()), m.V->size());
    const int iv = buf.view({m.F->data(), m.F->size() * 12, -1}, kElementArrayBuffer);
    const int ia = buf.accessor(iv, kUInt, m.F->size() * 3, "SCALAR");
    const int pv = buf.view({m.V->data(), m.V->size() * 12, -1}, kArrayBuffer);
    const int pa = buf.accessor(pv, kFloat, m.V->size(), "VEC3", vec3(b, 0), vec3(b, 3));
    jm.push_back({{"name", m.name},
                  {"primitives", json::array({{{"attributes", {{"POSITION", pa}}}, {"indices", ia}, {"material", 0}}})}});
    roots.push_back(nodes.size());
    nodes.push_back({{"name", m.name}, {"mesh", jm.size() - 1}});
  }
  doc["meshes"] = jm;
  doc["nodes"] = nodes;
  doc["scenes"] = json::array({{{"nodes", roots}}});
  doc["bufferViews"] = buf.views;
  doc["accessors"] = buf.accessors;
  if (binary) {
    doc["buffers"] = json::array({{{"byteLength", buf.size}}});
    write_glb(path, doc, buf, nullptr);
    return;
  }
  std::string uri = "data:application/octet-stream;base64,";
  uri.reserve(uri.size() + buf.size * 4 / 3 + 4);
  std::vector<unsigned char> all;
  all.reserve(buf.size);
  for (const Segment& s : buf.segments) {
    const auto* p = static_cast<const unsigned char*>(s.data);
    all.insert(all.end(), p, p + s.bytes);
  }
  base64_append(uri, all.data(), all.size());
  doc["buffers"] = json::array({{{"byteLength", buf.size}, {"uri", uri}}});
  write_file_atomically(path, doc.dump(-1, ' ', false, json::error_handler_t::replace) + "\n");
}

GltfAnimationWriter::GltfAnimationWriter(std::filesystem::path path, std::vector<std::string> names,
                                         std::vector<const std::vector<std::array<std::uint32_t, 3>>*> F,
                                         std::vector<std::vector<Eigen::Vector3f>> reference, int max_frames)
    : path_(std::move(path)), names_(std::move(names)), F_(std::move(F)), ref_(std::move(reference)) {
  tmp_ = path_;
  tmp_ += ".frames.tmp." + std::to_string(::getpid());
  frames_.open(tmp_, std::ios::binary | std::ios::in | std::ios::out | std::ios::trunc);
  if (!frames_) throw OutputError("cannot write '" + tmp_.string() + "': " + std::strerror(errno));
  // Room for the JSON: a bound per part (mesh, node, sampler, channel, names written twice and escaped at
  // most 6x) and per morph target (view ~90 bytes, accessor with float min/max ~250, target, name, weight),
  // generously rounded up; it costs ~0.1 MB per 250 frames, against hundreds of MB of targets.
  reserved_frames_ = std::max(max_frames, 2);
  std::uint64_t room = 8192;
  for (const auto& n : names_) room += 2048 + 12 * n.size() + static_cast<std::uint64_t>(reserved_frames_) * 512;
  json_reserved_ = (room + 3) / 4 * 4;
  frames_base_ = 12 + 8 + json_reserved_ + 8;
  frames_.seekp(static_cast<std::streamoff>(frames_base_));
  if (!frames_) throw OutputError("cannot write '" + tmp_.string() + "': " + std::strerror(errno));
}

GltfAnimationWriter::~GltfAnimationWriter() {
  frames_.close();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void GltfAnimationWriter::add_frame(double time, const std::vector<std::vector<Eigen::Vector3f>>& positions) {
  for (std::size_t p = 0; p < ref_.size(); ++p) {
    const auto& x = positions[p];
    const auto& r = ref_[p];
    scratch_.resize(3 * r.size());
    for (std::size_t i = 0; i < r.size(); ++i)
      for (int k = 0; k < 3; ++k) scratch_[3 * i + k] = x[i][k] - r[i][k];
    minmax_.push_back(bounds(scratch_.data(), r.size()));
    frames_.write(reinterpret_cast<const char*>(scratch_.data()), static_cast<std::streamsize>(scratch_.size() * 4));
  }
  if (!frames_) throw OutputError("cannot write '" + tmp_.string() + "': write failed (disk full?)");
  times_.push_back(time);
}

void GltfAnimationWriter::finish(int max_frames, double time_scale) {
  frames_.flush();
  if (!frames_) throw OutputError("cannot write '" + tmp_.string() + "': write failed (disk full?)");
  const std::size_t n = times_.size();
  const std::vector<std::size_t> keep = frames_to_keep(n, max_frames);
  // Animation times must increase strictly.
  std::vector<float> t;
  std::vector<std::size_t> kept;
  for (std::size_t k : keep) {
    const float tk = static_cast<float>(times_[k] * time_scale);
    if (!t.empty() && !(tk > t.back())) continue;
    t.push_back(tk);
    kept.push_back(k);
  }
  const std::size_t nt = kept.size();
  std::vector<std::uint64_t> part_bytes(ref_.size());
  std::uint64_t frame_bytes = 0;
  for (std::size_t p = 0; p < ref_.size(); ++p) frame_bytes += (part_bytes[p] = ref_[p].size() * 12);
  // In place when every frame is kept (dropped ones with repeated times are left unreferenced in the buffer)
  // and the reservation holds them; else the kept frames are copied into a new file.
  const bool in_place = n == keep.size() && n <= static_cast<std::size_t>(reserved_frames_);

  std::vector<float> weights(nt * nt, 0.0f);
  for (std::size_t j = 0; j < nt; ++j) weights[j * nt + j] = 1.0f;
  auto build = [&](bool place_frames_first) {
    json doc = base_document();
    BufferBuilder buf;
    if (place_frames_first) buf.size = n * frame_bytes;  // the frames occupy the buffer's start
    json meshes = json::array(), nodes = json::array(), roots = json::array();
    for (std::size_t p = 0; p < ref_.size(); ++p) {
      const auto b = bounds(reinterpret_cast<const float*>(ref_[p].data()), ref_[p].size());
      const int iv = buf.view({F_[p]->data(), F_[p]->size() * 12, -1}, kElementArrayBuffer);
      const int ia = buf.accessor(iv, kUInt, F_[p]->size() * 3, "SCALAR");
      const int pv = buf.view({ref_[p].data(), part_bytes[p], -1}, kArrayBuffer);
      const int pa = buf.accessor(pv, kFloat, ref_[p].size(), "VEC3", vec3(b, 0), vec3(b, 3));
      json targets = json::array(), target_names = json::array();
      std::uint64_t within = 0;
      for (std::size_t q = 0; q < p; ++q) within += part_bytes[q];
      for (std::size_t j = 0; j < nt; ++j) {
        const std::size_t k = kept[j];
        const auto& mm = minmax_[k * ref_.size() + p];
        const std::uint64_t at = k * frame_bytes + within;  // within the frames
        const int tv = place_frames_first
                           ? buf.view_at(at, part_bytes[p], kArrayBuffer)
                           : buf.view({nullptr, part_bytes[p], static_cast<std::int64_t>(frames_base_ + at)}, kArrayBuffer);
        targets.push_back({{"POSITION", buf.accessor(tv, kFloat, ref_[p].size(), "VEC3", vec3(mm, 0), vec3(mm, 3))}});
        target_names.push_back("frame " + std::to_string(k));
      }
      json w = json::array();
      for (std::size_t j = 0; j < nt; ++j) w.push_back(j + 1 == nt ? 1.0 : 0.0);  // still: the last frame
      json prim = {{"attributes", {{"POSITION", pa}}}, {"indices", ia}, {"material", 0}};
      if (nt) prim["targets"] = targets;
      json mesh = {{"name", names_[p]}, {"primitives", json::array({prim})}};
      if (nt) {
        mesh["weights"] = w;
        mesh["extras"] = {{"targetNames", target_names}};
      }
      meshes.push_back(mesh);
      roots.push_back(nodes.size());
      nodes.push_back({{"name", names_[p]}, {"mesh", meshes.size() - 1}});
    }
    if (nt >= 2 && !ref_.empty()) {
      const int tv = buf.view({t.data(), nt * 4, -1}, 0);
      const int ta = buf.accessor(tv, kFloat, nt, "SCALAR", json::array({t.front()}), json::array({t.back()}));
      const int wv = buf.view({weights.data(), weights.size() * 4, -1}, 0);
      const int wa = buf.accessor(wv, kFloat, weights.size(), "SCALAR");
      json samplers = json::array(), channels = json::array();
      for (std::size_t p = 0; p < ref_.size(); ++p) {
        samplers.push_back({{"input", ta}, {"output", wa}, {"interpolation", "LINEAR"}});
        channels.push_back({{"sampler", p}, {"target", {{"node", p}, {"path", "weights"}}}});
      }
      doc["animations"] = json::array({{{"name", "run"}, {"samplers", samplers}, {"channels", channels}}});
    }
    doc["meshes"] = meshes;
    doc["nodes"] = nodes;
    doc["scenes"] = json::array({{{"nodes", roots}}});
    doc["bufferViews"] = buf.views;
    doc["accessors"] = buf.accessors;
    doc["buffers"] = json::array({{{"byteLength", buf.size}}});
    return std::make_pair(std::move(doc), std::move(buf));
  };

  if (in_place) {
    auto [doc, buf] = build(true);
    if (finish_in_place(frames_, tmp_, path_, doc, buf, json_reserved_, frames_base_, frames_base_ + n * frame_bytes))
      return;
  }
  auto [doc, buf] = build(false);
  frames_.seekg(0);
  write_glb(path_, doc, buf, &frames_);
}

}  // namespace rf::exporter
