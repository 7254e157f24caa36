// An engine with EngineSettings::sortParticles on that holds ghosts does not
// sort (the ghosts keep their order): its neighbour list must then be stored
// in particle order exactly as with sorting off, so both give the same forces.
#include "TestScenes.hpp"

#include <gtest/gtest.h>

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

TEST(SortedGhosts, NeighbourListInParticleOrder)
{
    Engine sorted = packedWithGhosts(true);
    Engine unsorted = packedWithGhosts(false);
    sorted.run(3);
    unsorted.run(3);
    ASSERT_EQ(sorted.size(), unsorted.size());
    for (const auto& p : sorted.neighbourPairs()) ASSERT_NE(p.first, p.second);
    EXPECT_EQ(sorted.neighbourPairs(), unsorted.neighbourPairs());
    for (std::size_t i = 0; i < sorted.ownedCount(); ++i)
    {
        ASSERT_EQ(sorted.ids()[i], unsorted.ids()[i]);
        EXPECT_EQ(sorted.contactForces()[i], unsorted.contactForces()[i]) << "particle " << i;
        EXPECT_EQ(sorted.positions()[i], unsorted.positions()[i]) << "particle " << i;
    }
}
