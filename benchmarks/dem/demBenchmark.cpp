// DEM engine benchmark: the scene of benchmarks/dem/README.md (a closed box of
// triangles, spheres on a simple cubic lattice settle under gravity, then the
// settled bed is timed). Prints figures as "key: value" lines.
//
// Usage: demBenchmark [nx ny nz] [settleSteps] [measureSteps] [erosionRounds]
//   nx, ny, nz: lattice sites along x, y, z (20 20 35 -> 14000 particles in
//   0.05 x 0.05 x 0.1 m); the box is nx*2.5 mm x ny*2.5 mm x 0.1 m.
//   erosionRounds (0 = off, default): after the timed run, the settled state is
//   loaded into two engines, one with an erosion::ErosionAccumulator (SIEM and
//   Finnie, the six walls as patches) as observer; both run measureSteps steps
//   in erosionRounds interleaved chunks (rotating order, a third engine with a
//   do-nothing observer beside them), timed per chunk, which gives
//   erosion_overhead_percent = 100 (t_with - t_without)/t_without (thread CPU
//   time; the wall-time figure is printed too).
#include "dem/Engine.hpp"
#include "erosion/ErosionAccumulator.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

using dem::Vec3;

namespace {

void addBox(dem::Engine& eng, int material, const Vec3& lo, const Vec3& hi)
{
    const Vec3 c[8] = {
        {lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), lo.z()}, {lo.x(), hi.y(), lo.z()},
        {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()}, {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
    const std::vector<Vec3> pts(c, c + 8);
    // Six quads (two triangles each), normals into the box.
    eng.addWallPatch("zmin", material, pts, {{0, 1, 2, 3}});
    eng.addWallPatch("zmax", material, pts, {{4, 7, 6, 5}});
    eng.addWallPatch("xmin", material, pts, {{0, 3, 7, 4}});
    eng.addWallPatch("xmax", material, pts, {{1, 5, 6, 2}});
    eng.addWallPatch("ymin", material, pts, {{0, 4, 5, 1}});
    eng.addWallPatch("ymax", material, pts, {{3, 2, 6, 7}});
}

//- The six walls of addBox as erosion patches (same order, one face each).
erosion::ErosionAccumulator makeErosion(const Vec3& lo, const Vec3& hi, double mu)
{
    const Vec3 L = hi - lo;
    const double axy = L.x()*L.y(), ayz = L.y()*L.z(), axz = L.x()*L.z();
    std::vector<erosion::PatchSpec> patches = {
        {"zmin", {axy}, 0}, {"zmax", {axy}, 0}, {"xmin", {ayz}, 0},
        {"xmax", {ayz}, 0}, {"ymin", {axz}, 0}, {"ymax", {axz}, 0}};
    // A mild steel: p ~ 3 x Vickers hardness (1.5 GPa), lambda = 1/4.
    erosion::WallMaterial steel{"steel", 4.5e9, 0.25, 7800};
    erosion::FrictionTable friction(1, 6, mu);
    erosion::Models models;
    models.siem = true;
    models.finnie = true;
    return erosion::ErosionAccumulator(patches, {steel}, friction, models);
}

//- An observer that does nothing: the engine's own cost of having observers.
struct NullObserver final : dem::WallContactObserver
{
    std::size_t seen = 0;
    void observe(double, const dem::WallContact*, std::size_t n, const std::uint64_t*, std::size_t) override
    {
        seen += n;
    }
};

double seconds(std::chrono::steady_clock::duration d)
{
    return std::chrono::duration<double>(d).count();
}

//- CPU time of this thread [s] (insensitive to time spent descheduled).
double cpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9*static_cast<double>(ts.tv_nsec);
}

} // namespace

int main(int argc, char** argv)
{
    int nx = 20, ny = 20, nz = 35;
    long settle = 20000, measure = 20000;
    if (argc >= 4)
    {
        nx = std::atoi(argv[1]);
        ny = std::atoi(argv[2]);
        nz = std::atoi(argv[3]);
    }
    if (argc >= 5) settle = std::atol(argv[4]);
    if (argc >= 6) measure = std::atol(argv[5]);
    int erosionRounds = 0;
    if (argc >= 7) erosionRounds = std::atoi(argv[6]);

    const double a = 2.5e-3, R = 1e-3;
    dem::EngineSettings set;
    set.skin = 0.5e-3;
    // Impacts of the collapsing lattice reach ~1 m/s; with E = 5 MPa the
    // overlap of such impacts approaches 10 % of R, which this scene accepts.
    set.maxOverlapRatio = 0.3;
    dem::Engine eng(set);
    const int m = eng.addMaterial({"glass", 5e6, 0.3, 2500});
    eng.setPairProperties(m, m, {0.6, 0.5});
    const Vec3 boxHi(nx*a, ny*a, 0.1);
    addBox(eng, m, Vec3::Zero(), boxHi);
    std::vector<Vec3> x;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j)
            for (int k = 0; k < nz; ++k) x.push_back(Vec3((i + 0.5)*a, (j + 0.5)*a, (k + 0.5)*a));
    eng.insertParticles(x, std::vector<double>(x.size(), R), m);
    eng.setGravity({0, 0, -9.81});
    eng.setTimeStep(1e-5);

    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    eng.run(settle);
    std::stringstream settled;
    if (erosionRounds > 0) eng.save(settled);
    const auto t1 = clock::now();
    const long builds0 = eng.neighbourListBuilds();
    eng.run(measure);
    const auto t2 = clock::now();
    const double sSettle = std::chrono::duration<double>(t1 - t0).count();
    const double sMeasure = std::chrono::duration<double>(t2 - t1).count();
    const double n = static_cast<double>(eng.size());
    const double rate = n*static_cast<double>(measure)/sMeasure;

    std::printf("particles: %zu\n", eng.size());
    std::printf("settle_steps: %ld\nsettle_s: %.3f\nsettle_ns_per_particle_step: %.2f\n", settle, sSettle,
        1e9*sSettle/(n*static_cast<double>(settle)));
    std::printf("measure_steps: %ld\nmeasure_s: %.3f\n", measure, sMeasure);
    std::printf("neighbour_pairs: %zu\nwall_contacts: %zu\nlist_builds_measured: %ld\n",
        eng.neighbourPairs().size(), eng.wallContacts().size(), eng.neighbourListBuilds() - builds0);
    std::printf("kinetic_energy: %.6g\n", eng.kineticEnergy());
    {
        // FNV-1a over the bits of every position and velocity: two builds
        // that give the same state print the same figure
        std::uint64_t h = 1469598103934665603ull;
        const auto mix = [&h](const std::vector<dem::Vec3>& arr)
        {
            for (const dem::Vec3& p : arr)
                for (int c = 0; c < 3; ++c)
                {
                    std::uint64_t u;
                    const double d = p[c];
                    std::memcpy(&u, &d, sizeof u);
                    for (int s = 0; s < 64; s += 8) h = (h ^ ((u >> s) & 0xffu))*1099511628211ull;
                }
        };
        mix(eng.positions());
        mix(eng.velocities());
        std::printf("state_hash: %016llx\n", static_cast<unsigned long long>(h));
    }
    std::printf("ns_per_particle_step: %.3f\n", 1e9/rate);
    std::printf("particle_steps_per_s: %.6g\n", rate);
    std::printf("bytes_per_particle: %.1f\n", static_cast<double>(eng.memoryBytes())/n);

    if (erosionRounds <= 0 || measure <= 0) return 0;

    // Erosion overhead: the same steps from the same settled state, without (A)
    // and with (B) the accumulator, and (C) with an observer that does nothing,
    // interleaved in rounds (order rotating ABC, BCA, CAB, ...) so that a change
    // of the machine load hits all alike.
    const std::string state = settled.str();
    dem::Engine eng3[3];
    for (dem::Engine& e : eng3)
    {
        std::istringstream in(state);
        e.load(in);
    }
    dem::Engine& engA = eng3[0];
    dem::Engine& engB = eng3[1];
    erosion::ErosionAccumulator acc = makeErosion(Vec3::Zero(), boxHi, 0.5);
    NullObserver null;
    engB.addObserver(&acc);
    eng3[2].addObserver(&null);
    const long rounds = std::min<long>(erosionRounds, measure);
    double tw[3] = {0, 0, 0}, tc[3] = {0, 0, 0};
    std::vector<double> roundOverhead;
    double contactSum = 0;
    std::size_t contactMin = static_cast<std::size_t>(-1), contactMax = 0;
    long done = 0;
    for (long k = 0; k < rounds; ++k)
    {
        const long nk = measure*(k + 1)/rounds - done;
        done += nk;
        double w1[3] = {0, 0, 0};
        for (int pass = 0; pass < 3; ++pass)
        {
            const int which = static_cast<int>((k + pass) % 3);
            const double c0 = cpuSeconds();
            const auto s0 = clock::now();
            eng3[which].run(nk);
            w1[which] = seconds(clock::now() - s0);
            tc[which] += cpuSeconds() - c0;
            tw[which] += w1[which];
        }
        roundOverhead.push_back(100*(w1[1] - w1[0])/w1[0]);
        const std::size_t nc = engA.wallContacts().size();
        contactSum += static_cast<double>(nc);
        contactMin = std::min(contactMin, nc);
        contactMax = std::max(contactMax, nc);
    }
    const double tA = tw[0], tB = tw[1];
    acc.closeAll();
    std::sort(roundOverhead.begin(), roundOverhead.end());
    double eTot = 0, vSiem = 0, vFinnie = 0, impacts = 0;
    for (int p = 0; p < acc.nPatches(); ++p)
    {
        const erosion::PatchTotals pt = acc.totals(p);
        eTot += pt.shearImpactEnergy;
        vSiem += pt.erosionVolumeSIEM;
        vFinnie += pt.erosionVolumeFinnie;
        impacts += pt.wallImpacts;
    }
    const double steps = static_cast<double>(measure);
    std::printf("erosion_rounds: %ld\n", rounds);
    std::printf("erosion_s_without: %.3f\nerosion_s_with: %.3f\nerosion_s_null_observer: %.3f\n",
        tw[0], tw[1], tw[2]);
    std::printf("erosion_cpu_s_without: %.3f\nerosion_cpu_s_with: %.3f\nerosion_cpu_s_null_observer: %.3f\n",
        tc[0], tc[1], tc[2]);
    std::printf("erosion_same_state: %s\n",
        engA.positions() == engB.positions() && engA.velocities() == engB.velocities()
        && engA.positions() == eng3[2].positions() ? "yes" : "no");
    std::printf("wall_contacts_per_step: %.1f (min %zu, max %zu over %ld samples)\n",
        contactSum/static_cast<double>(rounds), contactMin, contactMax, rounds);
    std::printf("wall_contacts_per_particle: %.3f\n", contactSum/static_cast<double>(rounds)/n);
    std::printf("wall_impacts_per_step: %.3f\n", impacts/steps);
    std::printf("erosion_shear_energy_J: %.6g\nerosion_volume_siem_m3: %.6g\nerosion_volume_finnie_m3: %.6g\n",
        eTot, vSiem, vFinnie);
    // The accumulator's own cost per contact record: with minus null observer (CPU).
    std::printf("erosion_accumulator_ns_per_wall_contact: %.2f\n",
        1e9*(tc[1] - tc[2])/std::max(1.0, static_cast<double>(null.seen)));
    std::printf("erosion_overhead_round_wall_percent: min %.2f median %.2f max %.2f\n",
        roundOverhead.front(), roundOverhead[roundOverhead.size()/2], roundOverhead.back());
    std::printf("null_observer_overhead_percent: %.2f (wall %.2f)\n",
        100*(tc[2] - tc[0])/tc[0], 100*(tw[2] - tA)/tA);
    std::printf("erosion_overhead_wall_percent: %.2f\n", 100*(tB - tA)/tA);
    // The figure: thread CPU time, which time spent descheduled on a shared
    // machine does not blur (the wall-time figure is printed beside it).
    std::printf("erosion_overhead_percent: %.2f\n", 100*(tc[1] - tc[0])/tc[0]);
    return 0;
}
