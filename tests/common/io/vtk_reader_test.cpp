#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "TempFile.hpp"
#include "io/VtkReader.hpp"

namespace ariadne::io {
namespace {

using test::TempFile;
using ::testing::HasSubstr;

const char* kHeader = "# vtk DataFile Version 3.0\ndata\nASCII\nDATASET POLYDATA\n";

TEST(VtkReader, PointsInFreeLayoutWithVerticesAndIntensity) {
    const TempFile f(
        "a.vtk",
        std::string(kHeader) +
            "POINTS 3 float\n1 2 3 4 5\n6\n7 8 9 \nVERTICES 3 6\n1 0\n1 1\n1 2\n"
            "POINT_DATA 3\nSCALARS normals float 3\nLOOKUP_TABLE default\n0 0 1 0 0 1 0 0 1\n"
            "SCALARS intensity float\nLOOKUP_TABLE default\n0.1 0.2 0.3\n");
    const CloudReadResult r = ReadVtk(f.path());
    ASSERT_TRUE(r.ok()) << r.error;
    ASSERT_EQ(r.cloud.size(), 3u);
    EXPECT_TRUE(r.cloud.points[1].isApprox(Eigen::Vector3d(4, 5, 6)));
    ASSERT_TRUE(r.cloud.HasReflectance());
    EXPECT_NEAR(r.cloud.reflectance[2], 0.3f, 1e-6);
}

TEST(VtkReader, Errors) {
    const TempFile bad("b.vtk", std::string(kHeader) + "POINTS 2 float\n1 2 3\n4 oops 6\n");
    EXPECT_THAT(ReadVtk(bad.path()).error, HasSubstr("b.vtk:7: 'oops' is not a number"));
    const TempFile few("c.vtk", std::string(kHeader) + "POINTS 2 float\n1 2 3\n4\n");
    EXPECT_THAT(ReadVtk(few.path()).error, HasSubstr("file ends after 4 of 6 numbers"));
    const TempFile binary("d.vtk", "# vtk DataFile Version 3.0\ndata\nBINARY\nDATASET POLYDATA\n");
    EXPECT_THAT(ReadVtk(binary.path()).error,
                HasSubstr("d.vtk:3: only ASCII legacy VTK is supported"));
    const TempFile grid("e.vtk",
                        "# vtk DataFile Version 3.0\ndata\nASCII\nDATASET STRUCTURED_POINTS\n");
    EXPECT_THAT(ReadVtk(grid.path()).error, HasSubstr("e.vtk:4: expected 'DATASET POLYDATA'"));
    const TempFile none("f.vtk", std::string(kHeader) + "VERTICES 0 0\n");
    EXPECT_THAT(ReadVtk(none.path()).error, HasSubstr("no 'POINTS <count> <type>' line"));
}

}  // namespace
}  // namespace ariadne::io
