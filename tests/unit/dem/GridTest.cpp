// dem::CellGrid (dense cell lists) and dem::cellKey/CellKeyHash (hash grids).
#include "dem/Grid.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace dem;

TEST(Grid, IndexAndCoordinatesRoundTrip)
{
    CellGrid g;
    g.origin = Vec3(-1, 2, 0.5);
    g.h = 0.25;
    g.n = {{3, 5, 7}};
    EXPECT_EQ(g.cellCount(), 105u);
    std::set<int> seen;
    for (int ix = 0; ix < 3; ++ix)
    for (int iy = 0; iy < 5; ++iy)
    for (int iz = 0; iz < 7; ++iz)
    {
        const int c = g.index(ix, iy, iz);
        ASSERT_GE(c, 0);
        ASSERT_LT(c, 105);
        seen.insert(c);
        const std::array<int, 3> back = g.coordinates(c);
        ASSERT_EQ(back[0], ix);
        ASSERT_EQ(back[1], iy);
        ASSERT_EQ(back[2], iz);
        // The centre of a cell lies in it.
        EXPECT_EQ(g.indexOf(g.centre(ix, iy, iz)), c);
    }
    EXPECT_EQ(seen.size(), 105u);
    EXPECT_EQ(g.index(0, 0, 1), 1);        // z fastest
    EXPECT_EQ(g.index(0, 1, 0), 7);
    EXPECT_EQ(g.index(1, 0, 0), 35);
}

TEST(Grid, CellOfClampsAtTheUpperEdge)
{
    const Vec3 lo(0, 0, 0), hi(1.0, 0.5, 0.26);
    const CellGrid g = CellGrid::covering(lo, hi, 0.25, 1e9);
    EXPECT_EQ(g.h, 0.25);
    EXPECT_EQ(g.n[0], 5);   // floor(1/0.25) + 1: the upper face has its own cell row
    EXPECT_EQ(g.n[1], 3);
    EXPECT_EQ(g.n[2], 2);
    const std::array<int, 3> top = g.cellOf(hi);
    EXPECT_EQ(top[0], 4);
    EXPECT_EQ(top[1], 2);
    EXPECT_EQ(top[2], 1);
    // Beyond the upper edge: the last cell.
    const std::array<int, 3> out = g.cellOf(Vec3(7, 7, 7));
    EXPECT_EQ(out[0], 4);
    EXPECT_EQ(out[1], 2);
    EXPECT_EQ(out[2], 1);
    const std::array<int, 3> c = g.cellOf(Vec3(0.3, 0.24, 0.0));
    EXPECT_EQ(c[0], 1);
    EXPECT_EQ(c[1], 0);
    EXPECT_EQ(c[2], 0);
}

TEST(Grid, CoveringLimitsTheCellCount)
{
    const CellGrid g = CellGrid::covering(Vec3::Zero(), Vec3(1, 1, 1), 0.01, 1000);
    EXPECT_LE(static_cast<double>(g.cellCount()), 1000.0);
    EXPECT_GE(g.h, 0.01);
    // The step before had too many cells.
    const double h = g.h/1.25;
    const double before = std::pow(std::floor(1/h) + 1, 3);
    EXPECT_GT(before, 1000.0);
}

TEST(Grid, CellRangeClipsBoxes)
{
    CellGrid g;
    g.h = 1;
    g.n = {{4, 4, 4}};
    int c0[3], c1[3];
    ASSERT_TRUE(g.cellRange(Vec3(-3, 1.5, 2.0), Vec3(0.5, 2.5, 9), c0, c1));
    EXPECT_EQ(c0[0], 0); EXPECT_EQ(c1[0], 0);
    EXPECT_EQ(c0[1], 1); EXPECT_EQ(c1[1], 2);
    EXPECT_EQ(c0[2], 2); EXPECT_EQ(c1[2], 3);
    EXPECT_FALSE(g.cellRange(Vec3(-3, 0, 0), Vec3(-0.1, 1, 1), c0, c1));
    EXPECT_FALSE(g.cellRange(Vec3(0, 4.0, 0), Vec3(1, 5, 1), c0, c1));
}

TEST(Grid, HashKeyIsTheFloorCell)
{
    const Vec3 o(1, -2, 0.5);
    const double h = 0.5;
    const CellKey k = cellKey(Vec3(1.74, -2.0, 0.49), o, h);
    EXPECT_EQ(k[0], 1);
    EXPECT_EQ(k[1], 0);
    EXPECT_EQ(k[2], -1);   // floor, not truncation, below the origin
    const CellKey far = cellKey(Vec3(-1e6, 3e6, 1e5), o, h);
    EXPECT_EQ(far[0], -2000002);
    EXPECT_EQ(far[1], 6000004);
    EXPECT_EQ(far[2], 199999);
    // Any point type with operator[].
    const std::array<double, 3> p{{1.74, -2.0, 0.49}}, po{{1, -2, 0.5}};
    EXPECT_EQ(cellKey(p, po, h), k);

    // Neighbouring cells of a block have distinct hashes; a map finds them.
    CellKeyHash hash;
    std::set<std::size_t> hashes;
    CellMap<int> map;
    int n = 0;
    for (std::int64_t i = -5; i <= 5; ++i)
    for (std::int64_t j = -5; j <= 5; ++j)
    for (std::int64_t l = -5; l <= 5; ++l)
    {
        hashes.insert(hash({{i, j, l}}));
        map[{{i, j, l}}] = n++;
    }
    EXPECT_EQ(hashes.size(), 1331u);
    EXPECT_EQ(map.at({{-5, -5, -5}}), 0);
    EXPECT_EQ(map.at({{5, 5, 5}}), 1330);
    EXPECT_EQ(map.count({{6, 0, 0}}), 0u);
}
