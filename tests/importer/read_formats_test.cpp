// tests/importer/read_formats_test.cpp — every mesh format family, written by assimp's exporter from one
// small scene with nested transforms and a marker node, read back through import_assembly.
#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

#include "importer/import_assembly.hpp"
#include "importer/mass_properties.hpp"
#include "importer/primitive_meshes.hpp"
#include "tests/importer/importer_test_utils.hpp"

namespace rf::importer {
namespace {

using test::temp_dir;
using test::write_file;

aiMesh* to_ai_mesh(const TriMesh& m, const char* name) {
  auto* a = new aiMesh;
  a->mName = name;
  a->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  a->mMaterialIndex = 0;
  a->mNumVertices = static_cast<unsigned>(m.n_vertices());
  a->mVertices = new aiVector3D[a->mNumVertices];
  for (int v = 0; v < m.n_vertices(); ++v)
    a->mVertices[v] = aiVector3D(static_cast<float>(m.V(v, 0)), static_cast<float>(m.V(v, 1)), static_cast<float>(m.V(v, 2)));
  a->mNumFaces = static_cast<unsigned>(m.n_faces());
  a->mFaces = new aiFace[a->mNumFaces];
  for (int f = 0; f < m.n_faces(); ++f) {
    a->mFaces[f].mNumIndices = 3;
    a->mFaces[f].mIndices = new unsigned[3]{static_cast<unsigned>(m.F(f, 0)), static_cast<unsigned>(m.F(f, 1)),
                                            static_cast<unsigned>(m.F(f, 2))};
  }
  return a;
}

// root -> base (at x = 1, cube 0.2) -> arm (at y = 0.5 in base, turned 90 deg about z, box 0.1 x 0.2 x 0.3)
//                                        -> tip_marker (empty, at z = 0.3 in arm)
aiScene* make_scene() {
  auto* s = new aiScene;
  s->mNumMaterials = 1;
  s->mMaterials = new aiMaterial*[1]{new aiMaterial};
  s->mNumMeshes = 2;
  s->mMeshes = new aiMesh*[2]{to_ai_mesh(make_box(Vec3::Constant(0.2)), "cube"),
                              to_ai_mesh(make_box(Vec3(0.1, 0.2, 0.3)), "bar")};
  s->mRootNode = new aiNode("root");
  auto* base = new aiNode("base");
  base->mTransformation = aiMatrix4x4::Translation(aiVector3D(1, 0, 0), base->mTransformation);
  base->mNumMeshes = 1;
  base->mMeshes = new unsigned[1]{0};
  auto* arm = new aiNode("arm");
  aiMatrix4x4 rot, tr;
  aiMatrix4x4::RotationZ(static_cast<float>(M_PI / 2), rot);
  aiMatrix4x4::Translation(aiVector3D(0, 0.5f, 0), tr);
  arm->mTransformation = tr * rot;
  arm->mNumMeshes = 1;
  arm->mMeshes = new unsigned[1]{1};
  auto* marker = new aiNode("tip_marker");
  aiMatrix4x4::Translation(aiVector3D(0, 0, 0.3f), marker->mTransformation);
  arm->addChildren(1, &marker);
  base->addChildren(1, &arm);
  s->mRootNode->addChildren(1, &base);
  return s;
}

struct Format {
  const char* id;      // assimp exporter id
  const char* ext;
  bool keeps_nodes;    // names, transforms and empty nodes survive the round trip
  double volume = 0.014;
};

class ExportedFormat : public ::testing::TestWithParam<Format> {};

TEST_P(ExportedFormat, ReadsBackPartsVolumesAndPlacement) {
  const Format fmt = GetParam();
  const auto dir = temp_dir(std::string("fmt_") + fmt.id);
  const std::string file = (dir / (std::string("scene.") + fmt.ext)).string();
  {
    std::unique_ptr<aiScene> scene(make_scene());
    Assimp::Exporter ex;
    ASSERT_EQ(ex.Export(scene.get(), fmt.id, file), aiReturn_SUCCESS) << ex.GetErrorString();
  }
  DiagnosticSink sink;
  const Assembly a = import_assembly(file, {}, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  double volume = 0;
  for (const auto& p : a.parts) {
    ASSERT_TRUE(p.mass) << p.name << "\n" << sink.format_all();
    EXPECT_TRUE(p.repair.closed()) << p.name;
    volume += p.mass->volume;
  }
  EXPECT_NEAR(volume, fmt.volume, 1e-6) << fmt.id;
  if (!fmt.keeps_nodes) return;
  ASSERT_EQ(a.parts.size(), 2u);
  const Part* base = nullptr;
  const Part* arm = nullptr;
  for (const auto& p : a.parts) {
    if (p.name.size() >= 4 && p.name.compare(p.name.size() - 4, 4, "base") == 0) base = &p;
    if (p.name.size() >= 3 && p.name.compare(p.name.size() - 3, 3, "arm") == 0) arm = &p;
  }
  ASSERT_TRUE(base && arm) << a.parts[0].name << ", " << a.parts[1].name;
  EXPECT_NE(arm->name.find("base/arm"), std::string::npos) << arm->name;  // node path
  EXPECT_LE((base->mass->com_W - Vec3(1, 0, 0)).norm(), 1e-6);
  EXPECT_LE((arm->mass->com_W - Vec3(1, 0.5, 0)).norm(), 1e-6);
  EXPECT_LE((arm->X_WP.R - Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix()).norm(), 1e-6);
  // The 0.1 x 0.2 x 0.3 bar, turned 90 deg about z: world inertia about x uses its 0.2... x extent 0.2.
  const double m = 1000 * 0.006;
  EXPECT_NEAR(arm->mass->I_com_W(0, 0), m / 12 * (0.1 * 0.1 + 0.3 * 0.3), 1e-7);
  const Frame* marker = nullptr;
  for (const auto& f : a.frames)
    if (f.name.find("tip_marker") != std::string::npos) marker = &f;
  ASSERT_TRUE(marker);
  EXPECT_LE((marker->X_WF.p - Vec3(1, 0.5, 0.3)).norm(), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Assimp, ExportedFormat,
                         ::testing::Values(Format{"stl", "stl", false}, Format{"stlb", "stl", false},
                                           Format{"obj", "obj", false}, Format{"ply", "ply", false},
                                           Format{"plyb", "ply", false}, Format{"gltf2", "gltf", true},
                                           Format{"glb2", "glb", true}, Format{"collada", "dae", true},
                                           // assimp 5.2.5's 3MF exporter writes the first node's mesh only;
                                           // its FBX exporter writes files its own reader rejects (so no fbx here).
                                           Format{"3mf", "3mf", false, 0.008}),
                         [](const auto& info) { return std::string(info.param.id); });

// A COLLADA file declared Z-up keeps its axes (what URDF meshes need), unless asked otherwise.
constexpr char kZupDae[] = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="tri" name="tri"><mesh>
    <source id="pos"><float_array id="pos-a" count="12">0 0 0  1 0 0  0 1 0  0 0 2</float_array>
      <technique_common><accessor source="#pos-a" count="4" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#pos"/></vertices>
    <triangles count="4"><input semantic="VERTEX" source="#v" offset="0"/><p>0 2 1  0 1 3  1 2 3  0 3 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="tet" name="tet"><instance_geometry url="#tri"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";

TEST(ReadCollada, KeepsTheFileAxesByDefault) {
  const auto f = write_file(temp_dir("zup"), "tet.dae", kZupDae);
  DiagnosticSink sink;
  Assembly a = import_assembly(f.string(), {}, sink);
  ASSERT_EQ(a.parts.size(), 1u) << sink.format_all();
  const TriMesh W = world_mesh(a.parts[0]);
  EXPECT_NEAR(test::box_max(W).z(), 2.0, 1e-6);  // the tall axis stays z
  ImportOptions yup;
  yup.keep_file_axes = false;
  a = import_assembly(f.string(), yup, sink);
  ASSERT_EQ(a.parts.size(), 1u);
  EXPECT_NEAR(test::box_max(world_mesh(a.parts[0])).y(), 2.0, 1e-6);  // assimp's default: rotated to Y-up
}

TEST(ReadStl, UnitOptionConvertsMillimetresAndTheHeuristicWarns) {
  const auto f = write_file(temp_dir("mm"), "block.stl", test::binary_stl(make_box(Vec3(100, 20, 10))));
  DiagnosticSink sink;
  Assembly a = import_assembly(f.string(), {}, sink);
  ASSERT_EQ(a.parts.size(), 1u);
  EXPECT_NE(sink.format_all().find("block.stl: warning: part 'block': 102.5 m across"), std::string::npos)
      << sink.format_all();
  ImportOptions mm;
  mm.unit = 1e-3;
  DiagnosticSink sink2;
  a = import_assembly(f.string(), mm, sink2);
  EXPECT_TRUE(sink2.diagnostics().empty()) << sink2.format_all();
  EXPECT_NEAR(a.parts[0].mass->volume, 2e-5, 1e-12);
}

// A solid name written in Windows-1252 (as older CAD tools on Windows do) becomes a valid UTF-8 part name, with a
// warning, so that model.yaml, summary.json and the SVG written from it stay UTF-8 (common/utf8.hpp).
TEST(ReadStl, SolidNameThatIsNotUtf8IsReadAsWindows1252) {
  const auto f = write_file(temp_dir("latin1_solid"), "tet.stl",
                            R"(solid Bras_d)"
                            "\xE9"
                            R"(port
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 1 0
  vertex 1 0 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 0 0 1
 endloop
endfacet
facet normal -1 0 0
 outer loop
  vertex 0 0 0
  vertex 0 0 1
  vertex 0 1 0
 endloop
endfacet
facet normal 1 1 1
 outer loop
  vertex 1 0 0
  vertex 0 1 0
  vertex 0 0 1
 endloop
endfacet
endsolid
)");
  DiagnosticSink sink;
  const Assembly a = import_assembly(f.string(), {}, sink);
  ASSERT_EQ(a.parts.size(), 1u) << sink.format_all();
  EXPECT_EQ(a.parts[0].name, "Bras_déport");
  EXPECT_NE(sink.format_all().find("tet.stl: warning: 1 name is not UTF-8 in the file; read as Windows-1252 (first: "
                                   "'Bras_déport')"),
            std::string::npos)
      << sink.format_all();
}

// FBX: assimp 5.2.5's FBX exporter writes files its own reader rejects, so the round trip above cannot cover
// it; this is a minimal ASCII FBX 7.4 written by hand (a tetrahedron model under a parent node, with
// translations), the layout Autodesk's SDK writes: Objects (Geometry, Model), then Connections (child, parent).
constexpr char kFbx[] = R"(; FBX 7.4.0 project file
FBXHeaderExtension:  {
	FBXHeaderVersion: 1003
	FBXVersion: 7400
}
GlobalSettings:  {
	Version: 1000
	Properties70:  {
		P: "UpAxis", "int", "Integer", "",2
		P: "UnitScaleFactor", "double", "Number", "",1
	}
}
Objects:  {
	Geometry: 1000, "Geometry::tet", "Mesh" {
		Vertices: *12 {
			a: 0,0,0,1,0,0,0,1,0,0,0,1
		}
		PolygonVertexIndex: *12 {
			a: 0,2,-2,0,1,-4,1,2,-4,0,3,-3
		}
		GeometryVersion: 124
	}
	Model: 2000, "Model::arm", "Null" {
		Version: 232
		Properties70:  {
			P: "Lcl Translation", "Lcl Translation", "", "A",1,0,0
		}
	}
	Model: 3000, "Model::tet", "Mesh" {
		Version: 232
		Properties70:  {
			P: "Lcl Translation", "Lcl Translation", "", "A",0,2,0
		}
	}
}
Connections:  {
	C: "OO",2000,0
	C: "OO",3000,2000
	C: "OO",1000,3000
}
)";

TEST(ReadFbx, HandWrittenAsciiFbxKeepsNodesAndPlacement) {
  const auto f = write_file(temp_dir("fbx"), "tet.fbx", kFbx);
  DiagnosticSink sink;
  const Assembly a = import_assembly(f.string(), {}, sink);
  ASSERT_FALSE(sink.has_errors()) << sink.format_all();
  ASSERT_EQ(a.parts.size(), 1u) << sink.format_all();
  const Part& tet = a.parts[0];
  EXPECT_NE(tet.name.find("arm/tet"), std::string::npos) << tet.name;  // the node path
  ASSERT_TRUE(tet.mass);
  EXPECT_NEAR(tet.mass->volume, 1.0 / 6.0, 1e-12);
  // Centroid of the unit tetrahedron (1/4, 1/4, 1/4), moved by both translations.
  EXPECT_LE((tet.mass->com_W - Vec3(1.25, 2.25, 0.25)).norm(), 1e-9);
  EXPECT_NE(a.find_frame("arm"), nullptr);  // the empty parent node is kept as a frame
}

// A 3MF with no geometry "loads" in assimp as a scene without meshes: that is an error, not an empty model.
TEST(Read3mf, EmptyPackageIsAnError) {
  const auto dir = temp_dir("empty3mf");
  const std::string file = (dir / "empty.3mf").string();
  {
    aiScene scene;
    scene.mRootNode = new aiNode("root");
    scene.mNumMaterials = 1;
    scene.mMaterials = new aiMaterial*[1]{new aiMaterial};
    Assimp::Exporter ex;
    ASSERT_EQ(ex.Export(&scene, "3mf", file), aiReturn_SUCCESS) << ex.GetErrorString();
  }
  DiagnosticSink sink;
  const Assembly a = import_assembly(file, {}, sink);
  EXPECT_TRUE(a.parts.empty());
  EXPECT_NE(sink.format_all().find("empty.3mf: error: "), std::string::npos) << sink.format_all();
}

}  // namespace
}  // namespace rf::importer

namespace rf::importer {
namespace {

// Hand-written files shipped under tests/importer/data/ (also the fuzzer's seeds).
TEST(ShippedData, TetrahedronInObjAndPly) {
  for (const char* name : {"tetra.obj", "tetra.ply"}) {
    DiagnosticSink sink;
    const Assembly a = import_assembly((rf::test::source_path("tests/importer/data") / name).string(), {}, sink);
    ASSERT_EQ(a.parts.size(), 1u) << name << "\n" << sink.format_all();
    ASSERT_TRUE(a.parts[0].mass) << name;
    EXPECT_NEAR(a.parts[0].mass->volume, 1.0 / 3.0, 1e-12) << name;
    EXPECT_LE((a.parts[0].mass->com_W - Vec3(0.25, 0.25, 0.5)).norm(), 1e-12) << name;
  }
}

}  // namespace
}  // namespace rf::importer
