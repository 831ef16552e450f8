// A STEP solid whose faces all point into the material (an exporter that
// wrote every face reversed) is loaded the way a user means it: a layer
// through it has its material on the same side as that of the solid written
// the right way round. (OpenCASCADE's reader orients such a shell outward
// itself; native JSON bodies are turned by body_orientation.hpp.)
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRep_Builder.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <STEPControl_Writer.hxx>
#include <gp_Ax2.hxx>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/slice/layer_slicer.hpp"
#include "core/slice/patch_index.hpp"
#include "daemon/common/model_loader.hpp"

namespace lamina {
namespace {

std::string written_step(const TopoDS_Shape& shape, const std::string& name) {
    const auto directory = std::filesystem::temp_directory_path() / "lamina_inside_out_import_test";
    std::filesystem::create_directories(directory);
    const std::string path = (directory / name).string();
    STEPControl_Writer writer;
    writer.Transfer(shape, STEPControl_AsIs);
    EXPECT_EQ(writer.Write(path.c_str()), IFSelect_RetDone);
    return path;
}

// The same faces, each reversed, in a new shell and solid: what an exporter
// that got the orientation wrong writes.
TopoDS_Shape with_every_face_reversed(const TopoDS_Shape& solid) {
    BRep_Builder builder;
    TopoDS_Shell shell;
    builder.MakeShell(shell);
    for (TopExp_Explorer face(solid, TopAbs_FACE); face.More(); face.Next()) builder.Add(shell, face.Current().Reversed());
    shell.Closed(true);
    TopoDS_Solid reversed;
    builder.MakeSolid(reversed);
    builder.Add(reversed, shell);
    return reversed;
}

Layer layer_at(const Model& model, double z) {
    SliceSettings settings;
    const PatchIndex index = PatchIndex::build(model, settings);
    return LayerSlicer(index, settings).slice(z);
}

TEST(InsideOutImport, ASolidWrittenInsideOutSlicesLikeTheRightOne) {
    // A torus resting on z = 0: R 20, r 5.
    const TopoDS_Shape torus = BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(0, 0, 5), gp::DZ()), 20, 5).Shape();
    const Model right = load_model_file(written_step(torus, "torus.step"));
    const Model turned = load_model_file(written_step(with_every_face_reversed(torus), "torus_reversed.step"));
    for (const double z : {0.0, 5.0}) {
        const Layer a = layer_at(right, z), b = layer_at(turned, z);
        ASSERT_EQ(a.regions.size(), b.regions.size()) << "z " << z;
        ASSERT_EQ(a.touches.size(), b.touches.size()) << "z " << z;
        for (std::size_t t = 0; t < a.touches.size(); ++t)
            EXPECT_EQ(a.touches[t].side, b.touches[t].side) << "z " << z << ": the material is on the same side";
        for (std::size_t r = 0; r < a.regions.size(); ++r)
            EXPECT_EQ(a.regions[r].holes.size(), b.regions[r].holes.size()) << "z " << z;
    }
    const Layer on_bed = layer_at(turned, 0.0);
    ASSERT_EQ(on_bed.touches.size(), 1u);
    EXPECT_EQ(on_bed.touches[0].side, MaterialSide::above) << "a torus resting on the bed has its material above";
}

}  // namespace
}  // namespace lamina
