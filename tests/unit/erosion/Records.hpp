// Helpers to build synthetic dem::WallContact records for the erosion tests.
#pragma once

#include "dem/WallContact.hpp"
#include "erosion/ErosionAccumulator.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace testing_erosion {

inline dem::WallContact record
(
    std::uint64_t id, int patch, int face,
    const Eigen::Vector3d& normal,
    const Eigen::Vector3d& forceTangential,
    const Eigen::Vector3d& relVelocity,
    bool isNew,
    double mass = 1e-3,
    double radius = 1e-3
)
{
    dem::WallContact c;
    c.contactId = id;
    c.particle = static_cast<std::int32_t>(id);
    c.particleId = static_cast<std::int64_t>(id);
    c.patch = patch;
    c.face = face;
    c.point = Eigen::Vector3d::Zero();
    c.normal = normal;
    c.forceNormal = normal;
    c.forceTangential = forceTangential;
    c.relVelocity = relVelocity;
    c.centreVelocity = relVelocity;   // no spin
    c.overlap = 0.0;
    c.radius = radius;
    c.mass = mass;
    c.isNew = isNew;
    return c;
}

//- One steel-like wall material.
inline erosion::WallMaterial steel(double lambda = 0.25)
{
    erosion::WallMaterial m;
    m.name = "steel";
    m.flowPressure = 2e9;
    m.lambda = lambda;
    m.density = 7800.0;
    return m;
}

inline erosion::PatchSpec patch(const std::string& name, std::vector<double> areas, int mat = 0)
{
    erosion::PatchSpec p;
    p.name = name;
    p.faceAreas = std::move(areas);
    p.material = mat;
    return p;
}

inline void step(erosion::ErosionAccumulator& acc, double dt, const std::vector<dem::WallContact>& cs,
                 const std::vector<std::uint64_t>& ended = {})
{
    acc.observe(dt, cs.data(), cs.size(), ended.data(), ended.size());
}

inline double sum(const std::vector<double>& v)
{
    double s = 0.0;
    for (double x : v) s += x;
    return s;
}

} // namespace testing_erosion
