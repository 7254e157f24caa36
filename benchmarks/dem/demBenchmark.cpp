// DEM engine benchmark: the scene of benchmarks/dem/README.md (a closed box of
// triangles, spheres on a simple cubic lattice settle under gravity, then the
// settled bed is timed). Prints figures as "key: value" lines.
//
// Usage: demBenchmark [nx ny nz] [settleSteps] [measureSteps]
//   nx, ny, nz: lattice sites along x, y, z (20 20 35 -> 14000 particles in
//   0.05 x 0.05 x 0.1 m); the box is nx*2.5 mm x ny*2.5 mm x 0.1 m.
#include "dem/Engine.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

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

    const double a = 2.5e-3, R = 1e-3;
    dem::EngineSettings set;
    set.skin = 0.5e-3;
    // Impacts of the collapsing lattice reach ~1 m/s; with E = 5 MPa the
    // overlap of such impacts approaches 10 % of R, which this scene accepts.
    set.maxOverlapRatio = 0.3;
    dem::Engine eng(set);
    const int m = eng.addMaterial({"glass", 5e6, 0.3, 2500});
    eng.setPairProperties(m, m, {0.6, 0.5});
    addBox(eng, m, Vec3::Zero(), Vec3(nx*a, ny*a, 0.1));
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
    std::printf("ns_per_particle_step: %.3f\n", 1e9/rate);
    std::printf("particle_steps_per_s: %.6g\n", rate);
    std::printf("bytes_per_particle: %.1f\n", static_cast<double>(eng.memoryBytes())/n);
    return 0;
}
