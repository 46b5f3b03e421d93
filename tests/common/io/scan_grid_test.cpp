// ParseScanGrid: "WxH" as `ariadne segment --grid` and `explore --resolution` take it; every
// malformed text is refused with a message quoting it, and nothing half-parsed leaks out.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/ScanGrid.hpp"

namespace ariadne::io {
namespace {

using ::testing::HasSubstr;

TEST(ScanGrid, ParsesPointsBySlices) {
    struct Case {
        const char* text;
        int points, slices;
    };
    for (const Case& c :
         {Case{"181x256", 181, 256}, Case{"721x128", 721, 128}, Case{"360 x 226", 360, 226},
          Case{"19X12", 19, 12}, Case{" 2x2 ", 2, 2}, Case{"10000x10000", 10000, 10000}}) {
        const ScanGridParse g = ParseScanGrid(c.text);
        ASSERT_TRUE(g.ok()) << c.text << ": " << g.error;
        EXPECT_EQ(g.points_per_slice, c.points) << c.text;
        EXPECT_EQ(g.slices, c.slices) << c.text;
        EXPECT_EQ(g.Cells(), static_cast<std::size_t>(c.points) * c.slices) << c.text;
    }
}

TEST(ScanGrid, RefusesMalformedText) {
    for (const char* text :
         {"", "181", "x256", "181x", "181x256x2", "181*256", "-181x256", "+181x256", "181.0x256",
          "181x256abc", "1e2x256", "abcxdef", "181xx256", "18 1x256", "9999999999x2"}) {
        const ScanGridParse g = ParseScanGrid(text);
        EXPECT_FALSE(g.ok()) << "'" << text << "' was accepted";
        EXPECT_THAT(g.error, HasSubstr(std::string("'") + text + "' is not POINTSxSLICES"));
        EXPECT_EQ(g.Cells(), 0u) << text;
    }
}

TEST(ScanGrid, RefusesGridsNoScannerHas) {
    for (const char* text : {"1x256", "181x1", "0x0", "181x0"}) {
        const ScanGridParse g = ParseScanGrid(text);
        EXPECT_THAT(g.error, HasSubstr("must both be at least 2")) << text;
        EXPECT_EQ(g.Cells(), 0u) << text;
    }
    const ScanGridParse huge = ParseScanGrid("100000x100000");
    EXPECT_THAT(huge.error, HasSubstr("10000000000 cells, more than any scanner's"));
    EXPECT_EQ(huge.Cells(), 0u);
}

TEST(ScanGrid, GridTextIsTheHeaderForm) {
    EXPECT_EQ(GridText(181, 256), "181 x 256");
    const ScanGridParse g = ParseScanGrid(GridText(361, 128));
    EXPECT_EQ(g.points_per_slice, 361);
    EXPECT_EQ(g.slices, 128);
}

}  // namespace
}  // namespace ariadne::io
