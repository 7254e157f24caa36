// An engine with EngineSettings::sortParticles on that holds ghosts sorts its
// owned particles only: the ghosts keep their order (their owners send their
// motion in it), and its neighbour list, stored in particle order, must hold
// the same pairs as with sorting off and give the same forces up to the
// rounding of the sums in another order.
#include "TestScenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <map>
#include <random>

using namespace dem;

namespace {

Engine packedWithGhosts(bool sortParticles)
{
    EngineSettings s;
    s.sortParticles = sortParticles;
    Engine eng(s);
    const int m = eng.addMaterial({"glass", 5e7, 0.25, 2500});
    eng.setPairProperties(m, m, {0.7, 0.4});
    // Touching spheres on a jittered lattice, inserted in an order unrelated
    // to the cells.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(-1, 1);
    const double a = 1.98e-3, R = 1e-3;
    std::vector<Vec3> x;
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j)
            for (int k = 0; k < 6; ++k)
                x.push_back(Vec3(a*i, a*j, a*k) + 0.005*a*Vec3(U(rng), U(rng), U(rng)));
    std::shuffle(x.begin(), x.end(), rng);
    eng.insertParticles(x, std::vector<double>(x.size(), R), m);
    // Ghosts: a touching layer on top (z = 6a) of every other column.
    std::vector<ParticleState> ghosts;
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; j += 2)
        {
            ParticleState g;
            g.id = 100000 + 8*i + j;
            g.x = Vec3(a*i, a*j, 6*a);
            g.radius = R;
            g.material = m;
            ghosts.push_back(g);
        }
    eng.setGhosts(ghosts);
    eng.setTimeStep(1e-7);
    return eng;
}

} // namespace

TEST(SortedGhosts, OwnedSortedGhostsInPlace)
{
    Engine sorted = packedWithGhosts(true);
    Engine unsorted = packedWithGhosts(false);
    sorted.run(3);
    unsorted.run(3);
    ASSERT_EQ(sorted.size(), unsorted.size());
    ASSERT_EQ(sorted.ownedCount(), unsorted.ownedCount());
    const std::size_t no = sorted.ownedCount();

    // The owned particles were reordered; the ghosts are where setGhosts put them
    bool moved = false;
    for (std::size_t i = 0; i < no; ++i) moved = moved || sorted.ids()[i] != unsorted.ids()[i];
    EXPECT_TRUE(moved) << "inserted out of cell order, the owned particles must be sorted";
    for (std::size_t i = no; i < sorted.size(); ++i) ASSERT_EQ(sorted.ids()[i], unsorted.ids()[i]);

    // The same pairs, each once and none with itself
    auto pairs = [](const Engine& e)
    {
        std::vector<std::pair<std::int64_t, std::int64_t>> p = e.neighbourPairs();
        for (auto& q : p)
        {
            EXPECT_NE(q.first, q.second);
            if (q.first > q.second) std::swap(q.first, q.second);
        }
        std::sort(p.begin(), p.end());
        return p;
    };
    const auto ps = pairs(sorted);
    EXPECT_EQ(ps, pairs(unsorted));
    EXPECT_EQ(std::adjacent_find(ps.begin(), ps.end()), ps.end());

    // The same forces and positions, particle by particle (by id), to a few
    // roundings of the largest contact force (the sums run in another order)
    std::map<std::int64_t, std::size_t> at;
    double fMax = 0, xMax = 0;
    for (std::size_t i = 0; i < no; ++i)
    {
        at[unsorted.ids()[i]] = i;
        fMax = std::max(fMax, unsorted.contactForces()[i].norm());
        xMax = std::max(xMax, unsorted.positions()[i].cwiseAbs().maxCoeff());
    }
    ASSERT_GT(fMax, 0);
    for (std::size_t i = 0; i < no; ++i)
    {
        const std::size_t k = at.at(sorted.ids()[i]);
        for (int d = 0; d < 3; ++d)
        {
            EXPECT_NEAR(sorted.contactForces()[i][d], unsorted.contactForces()[k][d], 64*DBL_EPSILON*fMax)
                << "particle id " << sorted.ids()[i];
            EXPECT_NEAR(sorted.positions()[i][d], unsorted.positions()[k][d], 64*DBL_EPSILON*xMax)
                << "particle id " << sorted.ids()[i];
        }
    }
}
