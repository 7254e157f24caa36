// Per-particle arrays registered with Engine::addParticleArray stay aligned
// with the particles: a value that is a function of the particle's id stays
// that function of the id at its index through insertions, removals, sorting
// rebuilds, ghosts, adoption and restarts. The reorder hook's map remaps a
// caller's list of indices correctly.
#include "TestScenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>

using namespace dem;

namespace {

std::int32_t tagOf(std::int64_t id) { return static_cast<std::int32_t>(7*id + 3); }
Vec3 vecOf(std::int64_t id) { return Vec3(static_cast<double>(id), 0.5*static_cast<double>(id), -1.0); }

constexpr std::int32_t noTag = -1;
const Vec3 noVec(-9, -9, -9);

//- A dense random packing falling in a closed box: it rebuilds (and sorts)
//  its neighbour list often.
Engine denseScene()
{
    Engine eng;
    const int m = eng.addMaterial({"glass", 5e6, 0.3, 2500});
    eng.setPairProperties(m, m, {0.6, 0.5});
    const Vec3 lo(0, 0, 0), hi(0.02, 0.02, 0.04);
    demtest::addBox(eng, m, lo, hi);
    RandomInsertion ri;
    ri.boxMin = lo;
    ri.boxMax = Vec3(0.02, 0.02, 0.03);
    ri.count = 1200;
    ri.radiusMin = 0.5e-3;
    ri.radiusMax = 0.8e-3;
    ri.material = m;
    ri.velocity = Vec3(0.1, -0.05, -0.1);
    ri.seed = 11;
    eng.insertRandom(ri);
    eng.setGravity({0, 0, -9.81});
    eng.setTimeStep(5e-6);
    return eng;
}

//- Entries still at their initial value (new slots) get the function of the id.
void tagNew(const Engine& eng, ParticleArray<std::int32_t>& tag, ParticleArray<Vec3>& vec)
{
    for (std::size_t i = 0; i < eng.size(); ++i)
    {
        if (tag[i] == noTag) tag[i] = tagOf(eng.ids()[i]);
        if (vec[i] == noVec) vec[i] = vecOf(eng.ids()[i]);
    }
}

void expectAligned
(
    const Engine& eng, const ParticleArray<std::int32_t>& tag, const ParticleArray<Vec3>& vec,
    const char* when
)
{
    ASSERT_EQ(tag.size(), eng.size()) << when;
    ASSERT_EQ(vec.size(), eng.size()) << when;
    for (std::size_t i = 0; i < eng.size(); ++i)
    {
        ASSERT_EQ(tag[i], tagOf(eng.ids()[i])) << when << ": index " << i;
        ASSERT_EQ(vec[i], vecOf(eng.ids()[i])) << when << ": index " << i;
    }
}

} // namespace

TEST(ParticleArrays, FollowTheParticles)
{
    Engine eng = denseScene();
    ParticleArray<std::int32_t>& tag = eng.addParticleArray<std::int32_t>("tag", noTag);
    ParticleArray<Vec3>& vec = eng.addParticleArray("vec", noVec);
    EXPECT_EQ(tag.name(), "tag");
    EXPECT_EQ(tag.initial(), noTag);
    ASSERT_EQ(tag.size(), eng.size());
    for (std::size_t i = 0; i < eng.size(); ++i) ASSERT_EQ(tag[i], noTag);
    tagNew(eng, tag, vec);

    // Sorting rebuilds.
    const long builds0 = eng.neighbourListBuilds();
    eng.run(3000);
    EXPECT_GT(eng.neighbourListBuilds() - builds0, 10);
    expectAligned(eng, tag, vec, "after sorting rebuilds");

    // Removal of 40 % (the arrays shrink at the next rebuild).
    std::vector<std::int32_t> gone;
    for (std::int32_t i = 0; i < static_cast<std::int32_t>(eng.size()); ++i)
    {
        if (i % 5 < 2) gone.push_back(i);
    }
    eng.removeParticles(gone);
    expectAligned(eng, tag, vec, "after removal");
    eng.run(500);
    expectAligned(eng, tag, vec, "after removal and rebuilds");

    // Insertion: the new slots hold the initial value.
    const std::vector<std::int64_t> ids = eng.insertParticles(
        {Vec3(0.005, 0.005, 0.037), Vec3(0.015, 0.015, 0.037)}, {0.6e-3, 0.6e-3}, 0);
    for (const std::int64_t id : ids)
    {
        ASSERT_EQ(tag[eng.indexOf(id)], noTag);
        ASSERT_EQ(vec[eng.indexOf(id)], noVec);
    }
    tagNew(eng, tag, vec);
    expectAligned(eng, tag, vec, "after insertion");

    // Ghosts: slots after the owned particles, initial values, kept through an
    // insertion (which rotates the new owned particle before the ghosts).
    std::vector<ParticleState> ghosts;
    for (std::size_t i = 0; i < eng.size(); i += 9)
    {
        ParticleState g = eng.particleState(i);
        g.id += 1000000;
        g.x += Vec3(0.0, 0.0, 0.05);
        ghosts.push_back(g);
    }
    eng.setGhosts(ghosts);
    ASSERT_EQ(tag.size(), eng.size());
    for (std::size_t i = eng.ownedCount(); i < eng.size(); ++i)
    {
        ASSERT_EQ(tag[i], noTag);
        ASSERT_EQ(vec[i], noVec);
    }
    tagNew(eng, tag, vec);
    eng.insertParticle(Vec3(0.01, 0.01, 0.037), 0.6e-3, 0);
    tagNew(eng, tag, vec);
    expectAligned(eng, tag, vec, "after setGhosts and an insertion");
    eng.run(200);
    expectAligned(eng, tag, vec, "after steps with ghosts");

    // Adoption of a particle's state (a particle that moved from another domain).
    ParticleState s = eng.particleState(0);
    s.id = 5000000;
    s.x = Vec3(0.01, 0.005, 0.038);
    const std::int32_t k = eng.adoptParticle(s);
    ASSERT_EQ(tag[k], noTag);
    ASSERT_EQ(eng.ids()[k], 5000000);
    tagNew(eng, tag, vec);
    expectAligned(eng, tag, vec, "after adoptParticle");

    eng.setGhosts({});
    expectAligned(eng, tag, vec, "after removing the ghosts");
    eng.run(1000);
    expectAligned(eng, tag, vec, "at the end");

    // Restart: not part of the state; back to the initial value, right size.
    std::stringstream buf;
    eng.save(buf);
    Engine loaded;
    ParticleArray<std::int32_t>& tag2 = loaded.addParticleArray<std::int32_t>("tag", noTag);
    loaded.load(buf);
    ASSERT_EQ(tag2.size(), eng.size());
    for (std::size_t i = 0; i < tag2.size(); ++i) ASSERT_EQ(tag2[i], noTag);
    tag.fill(42);
    std::stringstream buf2;
    eng.save(buf2);
    eng.load(buf2);
    ASSERT_EQ(tag.size(), eng.size());
    ASSERT_EQ(vec.size(), eng.size());
    for (std::size_t i = 0; i < eng.size(); ++i)
    {
        ASSERT_EQ(tag[i], noTag);
        ASSERT_EQ(vec[i], noVec);
    }
    tagNew(eng, tag, vec);
    eng.run(500);
    expectAligned(eng, tag, vec, "after load");
}

TEST(ParticleArrays, ReorderHookRemapsIndexLists)
{
    Engine eng = denseScene();
    // A caller's list of indices (an arbitrary order) and the ids they stand for.
    std::vector<std::int32_t> list;
    for (std::int32_t i = 0; i < static_cast<std::int32_t>(eng.size()); i += 3) list.push_back(i);
    std::shuffle(list.begin(), list.end(), std::mt19937(5));
    std::vector<std::int64_t> want;
    for (const std::int32_t i : list) want.push_back(eng.ids()[i]);

    long calls = 0, removals = 0;
    eng.setReorderHook([&](const std::vector<std::int32_t>& oldToNew)
    {
        ++calls;
        ASSERT_EQ(oldToNew.size(), static_cast<std::size_t>(
            std::count_if(oldToNew.begin(), oldToNew.end(), [](std::int32_t k) { return k < 0; }))
            + eng.size());
        if (oldToNew.size() != eng.size()) ++removals;
        for (std::int32_t& i : list)
        {
            if (i >= 0) i = oldToNew[i];
        }
    });
    auto check = [&](const char* when)
    {
        for (std::size_t k = 0; k < list.size(); ++k)
        {
            if (list[k] < 0) continue;
            ASSERT_EQ(eng.ids()[list[k]], want[k]) << when << ": entry " << k;
        }
    };

    eng.run(2000);
    EXPECT_GT(calls, 5);
    check("after sorting rebuilds");
    std::vector<std::int32_t> gone;
    for (std::int32_t i = 0; i < static_cast<std::int32_t>(eng.size()); i += 4) gone.push_back(i);
    std::vector<std::int64_t> goneIds;
    for (const std::int32_t i : gone) goneIds.push_back(eng.ids()[i]);
    eng.removeParticles(gone);
    EXPECT_EQ(removals, 1);
    std::size_t dropped = 0;
    for (std::size_t k = 0; k < list.size(); ++k)
    {
        if (list[k] < 0)
        {
            ++dropped;
            EXPECT_NE(std::find(goneIds.begin(), goneIds.end(), want[k]), goneIds.end());
        }
    }
    EXPECT_GT(dropped, 0u);
    check("after removal");
    eng.run(1000);
    check("after removal and rebuilds");
}

TEST(ParticleArrays, NamesAreUnique)
{
    Engine eng = denseScene();
    eng.addParticleArray<double>("dragCoefficient");
    try
    {
        eng.addParticleArray<int>("dragCoefficient", 1);
        FAIL() << "a second array of the same name was accepted";
    }
    catch (const Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("'dragCoefficient'"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(eng.addParticleArray<int>("other"));
}

TEST(ParticleArrays, MemoryBytesCountThem)
{
    Engine eng = denseScene();
    eng.run(10);
    const std::size_t before = eng.memoryBytes();
    const ParticleArray<double>& a = eng.addParticleArray<double>("a", 1.5);
    EXPECT_EQ(a.bytes(), a.values().capacity()*sizeof(double));
    EXPECT_GE(a.bytes(), eng.size()*sizeof(double));
    EXPECT_EQ(eng.memoryBytes(), before + a.bytes());
}

// A caller's sort key (its cell of each particle, here horizontal slabs
// numbered from the top down) orders the particles at every rebuild; the
// motion is that of the run sorted by the engine's grid alone up to the
// round-off of the changed summation order, and the pair list still pairs
// the right particles (no false overlap stops the run).
TEST(ParticleArrays, SortKeyOrdersTheParticles)
{
    Engine keyed = denseScene();
    Engine plain = denseScene();
    ParticleArray<std::int32_t>& key = keyed.addParticleArray<std::int32_t>("cell", -1);
    keyed.setSortKey(&key);
    const double slab = 2e-3, top = 0.04;
    auto setKeys = [&]()
    {
        for (std::size_t i = 0; i < keyed.size(); ++i)
            key[i] = static_cast<std::int32_t>((top - keyed.positions()[i].z())/slab);
    };
    const long before = keyed.neighbourListBuilds();
    for (int s = 0; s < 400; ++s)
    {
        setKeys();
        keyed.step();
        plain.step();
    }
    EXPECT_GE(keyed.neighbourListBuilds() - before, 3);
    // Right after a rebuild the keys (as set before it) do not decrease
    setKeys();
    const long builds = keyed.neighbourListBuilds();
    for (int s = 0; s < 2000 && keyed.neighbourListBuilds() == builds; ++s)
    {
        keyed.step();
        plain.step();
        if (keyed.neighbourListBuilds() == builds) setKeys();
    }
    ASSERT_GT(keyed.neighbourListBuilds(), builds);
    std::size_t disorder = 0;
    for (std::size_t i = 1; i < keyed.size(); ++i) disorder += key[i] < key[i - 1];
    EXPECT_EQ(disorder, 0u);

    // Same motion: kinetic energy and the position of every particle by id
    const double ek = plain.kineticEnergy();
    EXPECT_NEAR(keyed.kineticEnergy(), ek, 1e-6*ek);
    double worst = 0;
    for (std::size_t i = 0; i < plain.size(); ++i)
    {
        const std::int32_t k = keyed.indexOf(plain.ids()[i]);
        ASSERT_GE(k, 0);
        worst = std::max(worst, (keyed.positions()[k] - plain.positions()[i]).norm());
    }
    std::printf("sort key: %zu particles, largest position difference %.3g m\n", plain.size(), worst);
    EXPECT_LT(worst, 1e-9);

    // The key stays the engine's after a restart
    std::stringstream state;
    keyed.save(state);
    keyed.load(state);
    setKeys();
    const long loaded = keyed.neighbourListBuilds();
    for (int s = 0; s < 4000 && keyed.neighbourListBuilds() == loaded; ++s)
    {
        keyed.step();
        if (keyed.neighbourListBuilds() == loaded) setKeys();
    }
    ASSERT_GT(keyed.neighbourListBuilds(), loaded);
    disorder = 0;
    for (std::size_t i = 1; i < keyed.size(); ++i) disorder += key[i] < key[i - 1];
    EXPECT_EQ(disorder, 0u) << "after load";
}
