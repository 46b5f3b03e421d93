#include <gtest/gtest.h>

#include <cstdlib>

#include "WorldTestUtil.hpp"
#include "support/TestPaths.hpp"
#include "world/WorldLookup.hpp"

namespace ariadne::world {
namespace {

TEST(WorldLookup, FindsShippedWorldsByName) {
    const WorldLocation castle = FindWorld("castle_hall");
    ASSERT_TRUE(castle.ok()) << castle.error;
    EXPECT_EQ(castle.file.filename(), "castle_hall.yaml");
    const auto names = ListWorlds();
    for (const char* name : {"castle_hall", "small_room", "office_floor", "cluttered_hall"}) {
        EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
    }
}

TEST(WorldLookup, UnknownNameListsTheAvailableWorlds) {
    const WorldLocation none = FindWorld("castle_hal");
    EXPECT_FALSE(none.ok());
    EXPECT_NE(none.error.find("unknown world 'castle_hal'; available worlds: "), std::string::npos)
        << none.error;
    EXPECT_NE(none.error.find("castle_hall, cluttered_hall, office_floor, small_room"),
              std::string::npos)
        << none.error;
    EXPECT_NE(none.error.find("searched: "), std::string::npos);
}

TEST(WorldLookup, TakesPathsAsTheyAre) {
    const auto file = ariadne::test::SourceDir() / "deploy/worlds/small_room.yaml";
    EXPECT_EQ(FindWorld(file.string()).file, file);
    const WorldLocation missing = FindWorld("/nonexistent/room.yaml");
    EXPECT_FALSE(missing.ok());
    EXPECT_NE(missing.error.find("does not exist"), std::string::npos);
}

TEST(WorldLookup, SearchesTheEnvironmentFolderFirst) {
    const test::TempDir dir;
    dir.Write("castle_hall.yaml", "format: ariadne-world/1\n");
    dir.Write("my_lab.yaml", "format: ariadne-world/1\n");
    ::setenv("ARIADNE_WORLDS_DIR", dir.path().c_str(), 1);
    const auto dirs = DefaultWorldDirs();
    ::unsetenv("ARIADNE_WORLDS_DIR");
    ASSERT_FALSE(dirs.empty());
    EXPECT_EQ(dirs.front(), dir.path());
    EXPECT_EQ(FindWorld("castle_hall", dirs).file, dir.path() / "castle_hall.yaml");
    EXPECT_EQ(FindWorld("my_lab", dirs).file, dir.path() / "my_lab.yaml");
    EXPECT_EQ(FindWorld("small_room", dirs).file.filename(),
              "small_room.yaml");  // from the source tree
}

TEST(WorldLookup, NoFolderSaysSo) {
    const WorldLocation none = FindWorld("castle_hall", {});
    EXPECT_NE(none.error.find("available worlds: none"), std::string::npos) << none.error;
    EXPECT_NE(none.error.find("set ARIADNE_WORLDS_DIR"), std::string::npos) << none.error;
}

}  // namespace
}  // namespace ariadne::world
