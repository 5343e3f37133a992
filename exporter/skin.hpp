// exporter/skin.hpp — deformed geometry: surfaces bound once to the model ("skinning"), then placed at
// every output frame from the node poses.
//
// A part is a triangle mesh in world coordinates at the reference configuration. Every vertex is bound
// once:
//   - rigid part: to its body's node, with its coordinates in the node frame: x = X_WN x_N;
//   - beam part: to one element e, a station s in [0, 1] and its coordinates l in the section frame at s,
//     the section frame following the helicoidal interpolation of the element,
//         H(s) = H_A exp(s log(H_A^-1 H_B)),   H_A = X_WN[a] X_NA, H_B = X_WN[b] X_NB,
//     so x = H(s) l. This is the same interpolation the element uses, so the surface is as smooth as the
//     centreline and reproduces constant-curvature (helical) shapes exactly.
// Placement returns x_ref + (x(X_WN) - x(X_0)): the reference term is evaluated by the same code at
// bind time, so an unloaded frame gives back the input vertices bit for bit.
//
// Junctions: consecutive elements of a plain beam share their end section frame, so their surfaces meet
// without a seam. Where a beam end is joined to another node (a rigid body or another beam, through a
// joint), a soft part's vertices within a blend length of that end move with a blend of the section frame
// and the other node: x = (1 - w) H(s) l + w X_WN[j] l_j, w = 1 at the end face falling smoothly to 0, so
// the soft surface meets the rigid part it touches without a tear whatever the joint does. At a joint to the
// ground the other side is static: x = (1 - w) H(s) l + w x_ref, so the end meets the ground's parts. A
// clamp holds the end section itself, so nothing is blended there.
//
// Ground parts (static): their vertices never move (x = x_ref at every frame).
//
// Beams without a CAD surface get one generated from their section (see beam_surface()).
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "solver/model.hpp"

namespace rf::exporter {

/// Cross-section geometry of a beam for its generated surface and the stress estimates.
struct BeamSection {
  enum class Kind { Equivalent, Circle, Tube, Rectangle } kind = Kind::Equivalent;
  double radius = 0.0;        // circle; tube outer radius [m]
  double inner_radius = 0.0;  // tube [m]
  double width = 0.0;         // rectangle, along the section's local y axis [m]
  double height = 0.0;        // rectangle, along the section's local z axis [m]
};

/// Area and second moments of a section, and the largest distances from the centroid (for
/// bending stress estimates sigma = M c / I).
struct SectionGeometry {
  double area = 0.0;        // A [m^2]
  double I_y = 0.0;         // int z^2 dA [m^4]
  double I_z = 0.0;         // int y^2 dA [m^4]
  double c_y = 0.0;         // max |y| [m]
  double c_z = 0.0;         // max |z| [m]
  bool round = true;        // circle or tube: bending stress from |M|, else |M_y| c_z / I_y + |M_z| c_y / I_z
};

/// The section of beam `b` when its shape is unknown: the circle with the same ratio EI/EA, i.e.
/// r = 2 sqrt(I/A) with I/A = EI/EA (E cancels) and EI the mean of EI2 and EI3.
BeamSection equivalent_section(const solver::Model& model, int beam);
/// Area, second moments and extreme fibres of a section (Equivalent is resolved for `beam` first).
SectionGeometry section_geometry(const solver::Model& model, int beam, const BeamSection& section);

/// v_blend_node value of a vertex blended with the ground: v_blend_local then holds its world position.
constexpr int kBlendGround = -2;

/// One bound part.
struct SkinPart {
  enum class Kind : std::uint8_t { Rigid = 0, Beam = 1, Static = 2 };  // Static: part of the ground
  std::string name;
  Kind kind = Kind::Beam;
  int owner = -1;                          // body index (Rigid), (first) beam index (Beam), -1 (Static)
  std::vector<Vec3> X_ref;                 // (#V) reference vertex positions in world [m]
  std::vector<std::array<std::uint32_t, 3>> F;  // (#F) triangles, counter-clockwise seen from outside
  std::vector<int> v_target;               // (#V) node (Rigid), element (Beam), -1 (Static)
  std::vector<double> v_s;                 // (#V) station in [0, 1] along the element (Beam only)
  std::vector<Vec3> v_local;               // (#V) coordinates in the node frame (Rigid) or section frame at s
  std::vector<Vec3> v_bound_ref;           // (#V) the binding evaluated at the reference poses
  // Junction blending (Beam only; all empty when no vertex is blended):
  std::vector<int> v_blend_node;           // (#V) node blended with, -1 none, kBlendGround the ground
  std::vector<double> v_blend_w;           // (#V) its weight w in [0, 1]
  std::vector<Vec3> v_blend_local;         // (#V) coordinates in that node's frame (world for the ground)
};

/// Every part of a model, in output order.
struct Skin {
  std::vector<SkinPart> parts;
  std::size_t vertex_count() const;
  std::size_t triangle_count() const;
};

/// Binds a mesh rigidly to body `body`. Throws std::invalid_argument on a bad index.
SkinPart bind_rigid_part(const solver::Model& model, int body, std::string name, std::vector<Vec3> X_ref,
                         std::vector<std::array<std::uint32_t, 3>> F);

/// Binds a mesh to the ground: a static part, placed at its reference vertices in every frame.
SkinPart bind_static_part(std::string name, std::vector<Vec3> X_ref, std::vector<std::array<std::uint32_t, 3>> F);

/// The nodes a beam's ends are joined to through joints: where a soft part blends (see the header comment).
/// -1: none; kBlendGround: a joint to the ground without a prescribed motion (the end blends into the static
/// ground there); a joint to another node comes first.
struct BeamJunctions {
  int start_node = -1, end_node = -1;  // the beam's own end nodes
  int start_partner = -1, end_partner = -1;
};
BeamJunctions beam_junctions(const solver::Model& model, int beam);

struct BeamBindOptions {
  bool blend = true;          // blend near joined ends (beam_junctions)
  double blend_length = 0.0;  // [m] along the beam; 0: the largest section radius of the part at that end
                              // (at most half the beam's length)
};

/// Binds a mesh around beam `beam` (a soft part): each vertex goes to the element and station whose section
/// plane contains it (candidates: the elements around the nearest station, from a hash grid; exact Newton on
/// s; where several sections contain it, as on the inside of a bend, the nearest to the centreline).
/// Vertices beyond the end faces (end caps) are rigid with the end section. Consecutive elements share
/// their end frame, so the binding is continuous across element ends. Blending near joined ends as above.
SkinPart bind_beam_part(const solver::Model& model, int beam, std::string name, std::vector<Vec3> X_ref,
                        std::vector<std::array<std::uint32_t, 3>> F, const BeamBindOptions& options = {});

/// Binds one mesh around several beams: a branched soft part, whose branches are welded by fixed joints where
/// they meet. Each vertex goes to the element and station of the beam whose section contains it best (the
/// criterion of bind_beam_part, over the elements around the nearest station of every beam), and blends
/// near joined ends as above: at a weld, into the other branch's end node, which moves with this end, so all
/// branches' vertices there follow one rigid motion and the surface does not tear where they meet. Vertex
/// order is kept. Throws std::invalid_argument on an empty list, a bad index or a beam without elements.
SkinPart bind_beams_part(const solver::Model& model, const std::vector<int>& beams, std::string name,
                         std::vector<Vec3> X_ref, std::vector<std::array<std::uint32_t, 3>> F,
                         const BeamBindOptions& options = {});

/// Generates and binds the surface of beam `beam` from its section: `segments` vertices around a round
/// section (4 corners for a rectangle), `rings_per_element` + 1 rings per element (shared at element
/// ends), closed by end caps. Vertex order: ring by ring from the beam's start.
SkinPart beam_surface(const solver::Model& model, int beam, const BeamSection& section, int segments = 16,
                      int rings_per_element = 4);

/// The default skin of a model: a generated surface for every beam (sections[b] when given, else the
/// equivalent circle). Rigid bodies have no surface until the importer provides their CAD meshes.
Skin default_skin(const solver::Model& model, const std::vector<BeamSection>& sections = {}, int segments = 16,
                  int rings_per_element = 4);

/// Per-frame cache: the helicoidal interpolation data of every element at the node poses X_WN.
struct ElementFrames {
  std::vector<SE3> H_A;    // (n_elements) section frame at the start
  std::vector<Vec6> d;     // (n_elements) log(H_A^-1 H_B)
  /// (n_elements) d = [u; theta a] prepared for the closed form of H_A exp(s d) (section_frame): theta = |w|,
  /// the unit axis a (any unit vector when theta = 0), and, multiplied by R_A: hat(a), a, u, a x u, a x (a x u).
  struct Helix {
    double theta = 0.0;
    Mat3 RA_K;
    Vec3 RA_a, RA_u, RA_a_u, RA_a_a_u, a;
  };
  std::vector<Helix> helix;
};
/// Fills `h` from an element's start frame and twist (compute_element_frames does it for every element).
void compute_helix(const SE3& H_A, const Vec6& d, ElementFrames::Helix& h);
void compute_element_frames(const solver::Model& model, const std::vector<SE3>& X_WN, ElementFrames& out);

/// Section frame at station s of element e: H_A exp(s d).
SE3 element_frame(const ElementFrames& ef, int e, double s);
/// The same pose from the per-element helix data: one sincos instead of a general SE(3) exponential (the
/// skin evaluates it once per vertex and frame), equal to element_frame to rounding.
SE3 section_frame(const ElementFrames& ef, int e, double s);

/// Places `part` at node poses X_WN (with `ef` computed for them); out gets #V positions.
void place_part(const SkinPart& part, const std::vector<SE3>& X_WN, const ElementFrames& ef,
                std::vector<Eigen::Vector3f>& out);
/// Same in double precision (tests).
void place_part(const SkinPart& part, const std::vector<SE3>& X_WN, const ElementFrames& ef, std::vector<Vec3>& out);

/// Stores a skin (binary, little-endian, versioned) so results can be re-exported without re-importing.
/// Written atomically; throws OutputError.
void save_skin(const std::filesystem::path& path, const Skin& skin);
/// Reads save_skin()'s file; throws std::runtime_error naming the file when it is unusable.
Skin load_skin(const std::filesystem::path& path);

}  // namespace rf::exporter
