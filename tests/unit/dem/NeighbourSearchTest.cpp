// Cell lists + Verlet skin against brute force on random polydisperse sets of
// moving spheres (a granular gas in a closed box, so that the particles move,
// collide, get re-sorted and the lists get rebuilt many times).
// Exact checks (no tolerance): after every rebuild the list is exactly the set
// of pairs closer than r_i + r_j + skin; at every step every touching pair is
// in the list; no pair is listed twice.
#include "TestScenes.hpp"

#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <set>

using namespace dem;

namespace {

void runGas(bool sorted, std::uint64_t seed)
{
    EngineSettings set;
    set.sortParticles = sorted;
    set.skin = 2e-4;
    Engine eng(set);
    const int m = eng.addMaterial({"p", 1e8, 0.3, 2500});
    eng.setPairProperties(m, m, {0.95, 0.3});
    const Vec3 lo(0, 0, 0), hi(0.03, 0.02, 0.02);
    demtest::addBox(eng, m, lo, hi, 2);
    RandomInsertion ins;
    ins.boxMin = lo;
    ins.boxMax = hi;
    ins.count = 600;
    ins.radiusMin = 3e-4;
    ins.radiusMax = 1.2e-3;   // size ratio 4
    ins.material = m;
    ins.seed = seed;
    eng.insertRandom(ins);
    std::mt19937 rng(static_cast<unsigned>(seed));
    std::uniform_real_distribution<double> U(-0.5, 0.5);
    for (std::size_t i = 0; i < eng.size(); ++i) eng.setVelocity(i, Vec3(U(rng), U(rng), U(rng)));
    eng.setTimeStep(1e-6);

    long lastBuild = -1, rebuildsChecked = 0;
    for (int s = 0; s < 2000; ++s)
    {
        eng.step();
        const auto& x = eng.positions();
        const auto& r = eng.radii();
        const auto& id = eng.ids();
        std::set<std::pair<std::int64_t, std::int64_t>> listed;
        for (auto p : eng.neighbourPairs())
        {
            if (p.first > p.second) std::swap(p.first, p.second);
            EXPECT_TRUE(listed.insert(p).second) << "pair listed twice";
        }
        const bool rebuilt = eng.neighbourListBuilds() != lastBuild;
        lastBuild = eng.neighbourListBuilds();
        std::set<std::pair<std::int64_t, std::int64_t>> withinCut;
        for (std::size_t i = 0; i < eng.size(); ++i)
        {
            for (std::size_t j = i + 1; j < eng.size(); ++j)
            {
                const double d2 = (x[j] - x[i]).squaredNorm();
                const std::pair<std::int64_t, std::int64_t> p{std::min(id[i], id[j]), std::max(id[i], id[j])};
                const double touch = r[i] + r[j];
                if (d2 < touch*touch) { ASSERT_TRUE(listed.count(p)) << "touching pair missing at step " << s; }
                const double cut = r[i] + r[j] + eng.skin();
                if (rebuilt && d2 < cut*cut) withinCut.insert(p);
            }
        }
        if (rebuilt)
        {
            ++rebuildsChecked;
            EXPECT_EQ(listed, withinCut) << "step " << s;
        }
    }
    std::printf("gas (sorted %d): %ld rebuilds checked exactly\n", sorted ? 1 : 0, rebuildsChecked);
    EXPECT_GE(rebuildsChecked, 10);
    // Ids are a permutation of 0..N-1 (sorting never loses or duplicates one).
    std::set<std::int64_t> ids(eng.ids().begin(), eng.ids().end());
    EXPECT_EQ(ids.size(), eng.size());
    EXPECT_EQ(*ids.rbegin(), static_cast<std::int64_t>(eng.size()) - 1);
}

} // namespace

TEST(NeighbourSearch, MatchesBruteForceSorted) { runGas(true, 17); }
TEST(NeighbourSearch, MatchesBruteForceUnsorted) { runGas(false, 23); }

// Tangential histories survive rebuilds and re-sorting: in a settled bed, a
// copy of the engine is forced to rebuild (and re-sort) its lists while the
// original is not; one step later both have the same histories, pair by pair
// (tolerance 1e-5 relative: float storage of the history, 6e-8, plus a
// different summation order of the forces).
TEST(NeighbourSearch, HistoriesSurviveRebuilds)
{
    Engine eng;
    const int m = eng.addMaterial({"p", 1e7, 0.3, 2500});
    eng.setPairProperties(m, m, {0.5, 0.5});
    demtest::addBox(eng, m, {0, 0, 0}, {0.02, 0.02, 0.04});
    RandomInsertion ins;
    ins.boxMin = {0, 0, 0};
    ins.boxMax = {0.02, 0.02, 0.04};
    ins.count = 400;
    ins.radiusMin = 8e-4;
    ins.radiusMax = 1.2e-3;
    ins.material = m;
    eng.insertRandom(ins);
    eng.setGravity({0, 0, -9.81});
    eng.setTimeStep(1e-5);
    eng.run(20000);   // 0.2 s: settled
    std::stringstream buf;
    eng.save(buf);
    Engine copy;
    copy.load(buf);
    const long builds = copy.neighbourListBuilds();
    copy.setPosition(0, copy.positions()[0]);   // invalidates the lists
    copy.step();
    eng.step();
    ASSERT_EQ(copy.neighbourListBuilds(), builds + 1);
    auto byId = [](const Engine& e)
    {
        std::map<std::pair<std::int64_t, std::int64_t>, Vec3> h;
        for (const PairHistory& p : e.pairHistories())
            h[{std::min(p.idA, p.idB), std::max(p.idA, p.idB)}] = p.idA < p.idB ? p.xi : Vec3(-p.xi);
        return h;
    };
    const auto a = byId(eng), b = byId(copy);
    EXPECT_GT(a.size(), 500u);
    EXPECT_EQ(a.size(), b.size());
    for (const auto& kv : a)
    {
        const auto it = b.find(kv.first);
        ASSERT_NE(it, b.end());
        EXPECT_LE((it->second - kv.second).norm(), 1e-5*kv.second.norm() + 1e-15);
    }
}
