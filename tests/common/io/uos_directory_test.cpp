// UosDirectory: the scans of a 3DTK folder in 3DTK's order, each with its .pose.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "TempDir.hpp"
#include "io/UosDirectory.hpp"

namespace ariadne::io {
namespace {

using ::testing::HasSubstr;

TEST(UosDirectory, ListsScansByNumberAndIgnoresOtherFiles) {
    const test::TempDir dir;
    for (const char* stem : {"scan010", "scan000", "scan002", "scan1000"}) {
        dir.Write(std::string(stem) + ".3d", "1 2 3\n");
        dir.Write(std::string(stem) + ".pose", "0 0 0\n0 0 0\n");
    }
    for (const char* other :
         {"scan000.frames", "scanabc.3d", "scan003.3d.bak", "notes.txt", "scan.3d"}) {
        dir.Write(other, "x");
    }
    std::filesystem::create_directory(dir.path() / "scan004.3d");  // a folder, not a scan
    const UosDirectoryListing listing = ListUosDirectory(dir.path());
    ASSERT_TRUE(listing.ok()) << listing.error;
    ASSERT_EQ(listing.scans.size(), 4u);
    EXPECT_EQ(listing.scans[0].index, 0);
    EXPECT_EQ(listing.scans[1].index, 2);
    EXPECT_EQ(listing.scans[2].index, 10);
    EXPECT_EQ(listing.scans[3].index, 1000);
    EXPECT_EQ(listing.scans[1].scan_path.filename(), "scan002.3d");
    EXPECT_EQ(listing.scans[1].pose_path.filename(), "scan002.pose");
}

TEST(UosDirectory, ErrorsSayWhatIsMissing) {
    const test::TempDir dir;
    EXPECT_THAT(ListUosDirectory(dir.path() / "nope").error, HasSubstr("nope: no such folder"));
    EXPECT_THAT(ListUosDirectory(dir.path()).error, HasSubstr("no scanNNN.3d files"));
    dir.Write("scan000.3d", "1 2 3\n");
    dir.Write("scan000.pose", "0 0 0\n0 0 0\n");
    dir.Write("scan001.3d", "1 2 3\n");
    EXPECT_THAT(ListUosDirectory(dir.path()).error,
                HasSubstr("scan001.pose: missing (every scanNNN.3d needs its .pose)"));
    dir.Write("scan001.pose", "0 0 0\n0 0 0\n");
    dir.Write("scan1.3d", "1 2 3\n");
    dir.Write("scan1.pose", "0 0 0\n0 0 0\n");
    EXPECT_THAT(ListUosDirectory(dir.path()).error, HasSubstr("have the same number"));
}

}  // namespace
}  // namespace ariadne::io
