// Small scene builders shared by the DEM unit tests.
#pragma once

#include "dem/Engine.hpp"

#include <cmath>
#include <random>
#include <vector>

namespace demtest {

using dem::Vec3;

//- A planar rectangle centre + s*u + t*v, s,t in [-L/2, L/2], cut into n x n
//  quads (each two triangles, diagonals alternating). Interior vertices are
//  moved in-plane by up to jitter*(L/n) (irregular but exactly planar mesh).
inline int addPlane
(
    dem::Engine& eng, const std::string& name, int material,
    const Vec3& centre, const Vec3& u, const Vec3& v, double L, int n,
    double jitter = 0, unsigned seed = 1
)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> U(-1, 1);
    std::vector<Vec3> pts;
    const double h = L/n;
    for (int i = 0; i <= n; ++i)
    {
        for (int j = 0; j <= n; ++j)
        {
            double s = -0.5*L + i*h, t = -0.5*L + j*h;
            if (i > 0 && i < n && j > 0 && j < n)
            {
                s += jitter*h*U(rng);
                t += jitter*h*U(rng);
            }
            pts.push_back(centre + s*u + t*v);
        }
    }
    std::vector<std::array<int, 3>> tris;
    std::vector<int> faces;
    auto id = [n](int i, int j) { return i*(n + 1) + j; };
    for (int i = 0; i < n; ++i)
    {
        for (int j = 0; j < n; ++j)
        {
            const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            const int f = i*n + j;
            if ((i + j) % 2 == 0)
            {
                tris.push_back({a, b, c});
                tris.push_back({a, c, d});
            }
            else
            {
                tris.push_back({a, b, d});
                tris.push_back({b, c, d});
            }
            faces.push_back(f);
            faces.push_back(f);
        }
    }
    return eng.addWallTriangles(name, material, pts, tris, faces);
}

//- Closed box [lo, hi] as six patches of quads (n x n per side), inner side
//  oriented consistently (normals point into the box).
inline void addBox(dem::Engine& eng, int material, const Vec3& lo, const Vec3& hi, int n = 1)
{
    const Vec3 c = 0.5*(lo + hi), L = hi - lo;
    auto side = [&](const std::string& name, int axis, bool high)
    {
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        std::vector<Vec3> pts;
        for (int i = 0; i <= n; ++i)
        {
            for (int j = 0; j <= n; ++j)
            {
                Vec3 p;
                p[axis] = high ? hi[axis] : lo[axis];
                p[a1] = lo[a1] + L[a1]*i/n;
                p[a2] = lo[a2] + L[a2]*j/n;
                pts.push_back(p);
            }
        }
        std::vector<std::vector<int>> faces;
        for (int i = 0; i < n; ++i)
        {
            for (int j = 0; j < n; ++j)
            {
                const int a = i*(n + 1) + j, b = (i + 1)*(n + 1) + j, cc = b + 1, d = a + 1;
                // (a1 x a2) = axis direction: normal +axis for a,b,cc order.
                if (high) faces.push_back({a, d, cc, b});
                else faces.push_back({a, b, cc, d});
            }
        }
        eng.addWallPatch(name, material, pts, faces);
    };
    (void)c;
    side("xmin", 0, false); side("xmax", 0, true);
    side("ymin", 1, false); side("ymax", 1, true);
    side("zmin", 2, false); side("zmax", 2, true);
}

inline double sphereMass(double rho, double R)
{
    return rho*4.0/3.0*dem::contact::pi*R*R*R;
}

} // namespace demtest
