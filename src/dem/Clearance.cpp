// Lower bounds of distances for multirate stepping: triangles and spheres.
#include "dem/Clearance.hpp"
#include "dem/WallMesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace dem {

// ========================================================= TriangleClearance

void TriangleClearance::build
(
    const std::vector<Vec3>& a, const std::vector<Vec3>& b, const std::vector<Vec3>& c,
    double cap, double maxCells
)
{
    a_ = a;
    b_ = b;
    c_ = c;
    cap_ = cap;
    start_.clear();
    tri_.clear();
    if (a_.empty() || !(cap > 0)) return;
    Vec3 lo = a_[0], hi = a_[0];
    for (std::size_t k = 0; k < a_.size(); ++k)
    {
        lo = lo.cwiseMin(a_[k]).cwiseMin(b_[k]).cwiseMin(c_[k]);
        hi = hi.cwiseMax(a_[k]).cwiseMax(b_[k]).cwiseMax(c_[k]);
    }
    const Vec3 grow = Vec3::Constant(cap);
    grid_ = CellGrid::covering(lo - grow, hi + grow, cap, maxCells);
    // Two passes (count, fill) over the cells each triangle's grown box covers.
    start_.assign(grid_.cellCount() + 1, 0);
    int c0[3], c1[3];
    for (int pass = 0; pass < 2; ++pass)
    {
        std::vector<std::int32_t> fill;
        if (pass == 1)
        {
            for (std::size_t k = 0; k + 1 < start_.size(); ++k) start_[k + 1] += start_[k];
            tri_.resize(static_cast<std::size_t>(start_.back()));
            fill.assign(start_.begin(), start_.end() - 1);
        }
        for (std::size_t k = 0; k < a_.size(); ++k)
        {
            const Vec3 tlo = a_[k].cwiseMin(b_[k]).cwiseMin(c_[k]) - grow;
            const Vec3 thi = a_[k].cwiseMax(b_[k]).cwiseMax(c_[k]) + grow;
            if (!grid_.cellRange(tlo, thi, c0, c1)) continue;
            for (int ix = c0[0]; ix <= c1[0]; ++ix)
            for (int iy = c0[1]; iy <= c1[1]; ++iy)
            for (int iz = c0[2]; iz <= c1[2]; ++iz)
            {
                const int cell = grid_.index(ix, iy, iz);
                if (pass == 0) ++start_[cell + 1];
                else tri_[fill[cell]++] = static_cast<std::int32_t>(k);
            }
        }
    }
}

double TriangleClearance::distance(const Vec3& x) const
{
    if (start_.empty()) return cap_;
    for (int d = 0; d < 3; ++d)
    {
        // Outside the grid, which covers every triangle grown by the cap.
        if (!(x[d] >= grid_.origin[d]) || x[d] >= grid_.origin[d] + grid_.n[d]*grid_.h) return cap_;
    }
    const int cell = grid_.indexOf(x);
    double d2 = cap_*cap_;
    for (std::int32_t k = start_[cell]; k < start_[cell + 1]; ++k)
    {
        const std::int32_t t = tri_[k];
        const Vec3 lo = a_[t].cwiseMin(b_[t]).cwiseMin(c_[t]);
        const Vec3 hi = a_[t].cwiseMax(b_[t]).cwiseMax(c_[t]);
        // The box's distance bounds the triangle's from below.
        if ((lo - x).cwiseMax(x - hi).cwiseMax(0.0).squaredNorm() >= d2) continue;
        const TrianglePoint p = closestPointOnTriangle(x, a_[t], b_[t], c_[t]);
        d2 = std::min(d2, (x - p.point).squaredNorm());
    }
    // The closest point carries round-off of a few ulps of the coordinates.
    const double scale = x.cwiseAbs().maxCoeff();
    return std::max(0.0, std::sqrt(d2) - 8*std::numeric_limits<double>::epsilon()*scale);
}

std::pair<const std::int32_t*, const std::int32_t*> TriangleClearance::near(const Vec3& x) const
{
    if (start_.empty()) return {nullptr, nullptr};
    for (int d = 0; d < 3; ++d)
    {
        if (!(x[d] >= grid_.origin[d]) || x[d] >= grid_.origin[d] + grid_.n[d]*grid_.h) return {nullptr, nullptr};
    }
    const int cell = grid_.indexOf(x);
    return {tri_.data() + start_[cell], tri_.data() + start_[cell + 1]};
}

namespace {

//- The first s >= 0 at which |m + w s| falls to R, from |m| > R (infinity if
//  it never does): the smaller root of |w|^2 s^2 + 2 (m.w) s + |m|^2 - R^2,
//  in the form that does not cancel
double entersBall(const Vec3& m, const Vec3& w, double R)
{
    const double A = w.squaredNorm(), B = m.dot(w), C = m.squaredNorm() - R*R;
    if (C <= 0) return 0;
    if (!(B < 0) || !(A > 0)) return std::numeric_limits<double>::infinity();
    const double disc = B*B - A*C;
    if (disc < 0) return std::numeric_limits<double>::infinity();
    return C/(std::sqrt(disc) - B);
}

} // namespace

double TriangleClearance::sweepTime(const Vec3& x, const Vec3& v, double R, double tMax) const
{
    const double speed = v.norm();
    if (!(R < cap_)) return 0;
    if (speed > 0) tMax = std::min(tMax, (cap_ - R)/speed);
    const auto list = near(x);
    if (list.first == list.second) return tMax;
    // The path's box grown by R: a triangle whose box it misses is out of reach.
    const Vec3 end = x + tMax*v;
    const Vec3 pLo = x.cwiseMin(end) - Vec3::Constant(R), pHi = x.cwiseMax(end) + Vec3::Constant(R);
    const double R2 = R*R;
    constexpr double tol = 1e-9;   // inside a face or an edge: a little more is earlier, never later
    double t = tMax;
    for (const std::int32_t* k = list.first; k != list.second; ++k)
    {
        const Vec3 &A = a_[*k], &B = b_[*k], &C = c_[*k];
        const Vec3 lo = A.cwiseMin(B).cwiseMin(C), hi = A.cwiseMax(B).cwiseMax(C);
        if ((lo - pHi).cwiseMax(pLo - hi).maxCoeff() > 0) continue;
        if ((x - closestPointOnTriangle(x, A, B, C).point).squaredNorm() < R2) return 0;
        // The planes at R over the face, on x's side
        const Vec3 e0 = B - A, e1 = C - A;
        const Vec3 nRaw = e0.cross(e1);
        const double nNorm = nRaw.norm();
        if (nNorm > 0)
        {
            const Vec3 n = nRaw/nNorm;
            const double d0 = n.dot(x - A), dv = n.dot(v);
            if (std::abs(d0) > R && d0*dv < 0)
            {
                const double s = (std::abs(d0) - R)/std::abs(dv);
                if (s < t)
                {
                    // Where it meets the plane, in the triangle's barycentric coordinates
                    const Vec3 q = x + s*v - A;
                    const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1);
                    const double d20 = q.dot(e0), d21 = q.dot(e1);
                    const double den = d00*d11 - d01*d01;
                    const double bv = (d11*d20 - d01*d21)/den, bw = (d00*d21 - d01*d20)/den;
                    if (bv >= -tol && bw >= -tol && bv + bw <= 1 + tol) t = s;
                }
            }
        }
        // The cylinders about the edges, where the foot is on the edge
        const Vec3* corner[3] = {&A, &B, &C};
        for (int j = 0; j < 3; ++j)
        {
            const Vec3& P = *corner[j];
            const Vec3 e = *corner[(j + 1)%3] - P;
            const double len2 = e.squaredNorm();
            if (!(len2 > 0)) continue;
            const Vec3 m = x - P;
            const Vec3 mPerp = m - (m.dot(e)/len2)*e, wPerp = v - (v.dot(e)/len2)*e;
            if (!(mPerp.squaredNorm() > R2)) continue;   // the corners' spheres meet it first
            const double s = entersBall(mPerp, wPerp, R);
            if (!(s < t)) continue;
            const double u = (m + s*v).dot(e)/len2;
            if (u >= -tol && u <= 1 + tol) t = s;
        }
        // The spheres about the corners
        for (int j = 0; j < 3; ++j) t = std::min(t, entersBall(x - *corner[j], v, R));
    }
    return std::max(0.0, t);
}

// ============================================================ SphereSnapshot

void SphereSnapshot::build
(
    const std::vector<Vec3>& centre, const std::vector<double>& radius,
    const std::vector<std::int64_t>& id, std::size_t n, double cellSize,
    const SphereLines* lines
)
{
    extra_.clear();
    hasLines_ = lines && lines->accelBound > 0;
    if (hasLines_)
    {
        V_ = lines->speedBound;
        A_ = lines->accelBound;
        margin_ = lines->margin;
    }
    for (Level& l : levels_)
    {
        l.entries.clear();
        l.start.clear();
        l.rMax = 0;
    }
    if (n == 0)
    {
        levels_.clear();
        return;
    }
    // Level 0: radii up to twice the smallest; level L: up to 8^L times that
    // (a query pays a few cells per level: few levels, each of a range of
    // radii narrow enough that its largest does not widen the search much)
    double rMin = radius[0];
    for (std::size_t i = 0; i < n; ++i) rMin = std::min(rMin, radius[i]);
    const double base = 2*std::max(rMin, 1e-300);
    levelOf_.resize(n);
    int nLevels = 1;
    for (std::size_t i = 0; i < n; ++i)
    {
        int L = 0;
        while (L < 20 && radius[i] > std::ldexp(base, 3*L)) ++L;
        levelOf_[i] = L;
        nLevels = std::max(nLevels, L + 1);
    }
    levels_.resize(static_cast<std::size_t>(nLevels));
    // Per level: the box of its centres, then a grid over it
    std::vector<std::size_t> count(levels_.size(), 0);
    std::vector<Vec3> lo(levels_.size()), hi(levels_.size());
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t L = static_cast<std::size_t>(levelOf_[i]);
        if (count[L]++ == 0) lo[L] = hi[L] = centre[i];
        lo[L] = lo[L].cwiseMin(centre[i]);
        hi[L] = hi[L].cwiseMax(centre[i]);
        levels_[L].rMax = std::max(levels_[L].rMax, radius[i]);
    }
    for (std::size_t L = 0; L < levels_.size(); ++L)
    {
        Level& l = levels_[L];
        if (count[L] == 0) continue;
        l.grid = CellGrid::covering
        (
            lo[L], hi[L], std::max(cellSize, l.rMax), std::max(64.0, 4.0*static_cast<double>(count[L]))
        );
        l.start.assign(l.grid.cellCount() + 1, 0);
        l.entries.resize(count[L]);
    }
    cellOf_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        Level& l = levels_[static_cast<std::size_t>(levelOf_[i])];
        cellOf_[i] = l.grid.indexOf(centre[i]);
        ++l.start[static_cast<std::size_t>(cellOf_[i]) + 1];
    }
    std::vector<std::vector<std::int32_t>> fill(levels_.size());
    for (std::size_t L = 0; L < levels_.size(); ++L)
    {
        std::vector<std::int32_t>& start = levels_[L].start;
        for (std::size_t k = 0; k + 1 < start.size(); ++k) start[k + 1] += start[k];
        if (!start.empty()) fill[L].assign(start.begin(), start.end() - 1);
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t L = static_cast<std::size_t>(levelOf_[i]);
        const std::int32_t k = fill[L][static_cast<std::size_t>(cellOf_[i])]++;
        Entry& e = levels_[L].entries[static_cast<std::size_t>(k)];
        e = {centre[i], radius[i], id[i]};
        if (hasLines_)
        {
            e.p = (*lines->p)[i];
            e.w = (*lines->w)[i];
            e.rPlain = (*lines->radius)[i];
            e.B = std::min(std::max((*lines->own)[i], 0.0), lines->horizon);
        }
    }
    if (hasLines_) findLineTimes(*lines);
}

void SphereSnapshot::add(const Vec3& centre, double radius, std::int64_t id)
{
    extra_.push_back({centre, radius, id});
}

template<class F, class L>
void SphereSnapshot::visit(const Vec3& x, double r, const L& limit, const F& f) const
{
    for (const Level& l : levels_)
    {
        if (l.entries.empty()) continue;
        const CellGrid& grid = l.grid;
        const std::vector<Entry>& entries = l.entries;
        const std::vector<std::int32_t>& start = l.start;
        // A sphere of this level farther than limit + r + rMax along any axis
        // is beyond the limit (the bound grown by a few ulps against the
        // round-off of the cell arithmetic)
        const auto half = [&] { return (limit() + r + l.rMax)*(1 + 1e-12) + 1e-12*grid.h; };
        const auto column = [&](int ix, int iy)
        {
            const double w = half();
            const double zq = x[2] - grid.origin[2];
            const int z0 = static_cast<int>(std::max(std::floor((zq - w)/grid.h), 0.0));
            const int z1 = static_cast<int>(std::min(std::floor((zq + w)/grid.h), static_cast<double>(grid.n[2] - 1)));
            if (z1 < z0) return;
            const int first = grid.index(ix, iy, z0), last = grid.index(ix, iy, z1);
            for (std::int32_t k = start[static_cast<std::size_t>(first)]; k < start[static_cast<std::size_t>(last) + 1]; ++k)
            {
                f(entries[static_cast<std::size_t>(k)]);
            }
        };
        int c0[3], c1[3];
        {
            const Vec3 w = Vec3::Constant(half());
            if (!grid.cellRange(x - w, x + w, c0, c1)) continue;
        }
        // x's own column first (its nearest spheres narrow the rest), then
        // the columns whose distance from x in the plane is within the bound
        const std::array<int, 3> own = grid.cellOf(x.cwiseMax(grid.origin));
        const bool ownIn = own[0] >= c0[0] && own[0] <= c1[0] && own[1] >= c0[1] && own[1] <= c1[1];
        if (ownIn) column(own[0], own[1]);
        for (int ix = c0[0]; ix <= c1[0]; ++ix)
        {
            const double x0 = grid.origin[0] + ix*grid.h;
            const double dx = std::max({0.0, x0 - x[0], x[0] - (x0 + grid.h)});
            for (int iy = c0[1]; iy <= c1[1]; ++iy)
            {
                if (ownIn && ix == own[0] && iy == own[1]) continue;
                const double y0 = grid.origin[1] + iy*grid.h;
                const double dy = std::max({0.0, y0 - x[1], x[1] - (y0 + grid.h)});
                const double w = half();
                if (dx*dx + dy*dy > w*w) continue;
                column(ix, iy);
            }
        }
    }
}

double SphereSnapshot::gapToAdded(const Vec3& x, double r, std::int64_t id, std::size_t first, double range) const
{
    double g = range;
    for (std::size_t k = first; k < extra_.size(); ++k)
    {
        const Entry& e = extra_[k];
        if (e.id != id) g = std::min(g, (x - e.c).norm() - r - e.r);
    }
    return g;
}

double SphereSnapshot::gap(const Vec3& x, double r, std::int64_t id, double range) const
{
    double g = gapToAdded(x, r, id, 0, range);
    visit(x, r, [&] { return g; }, [&](const Entry& e)
    {
        if (e.id != id) g = std::min(g, (x - e.c).norm() - r - e.r);
    });
    return g;
}

namespace {

//- The smallest |P + Q u| over u in [u0, u1].
double closest(const Vec3& P, const Vec3& Q, double u0, double u1)
{
    const double q2 = Q.squaredNorm();
    double u = q2 > 0 ? -P.dot(Q)/q2 : u0;
    u = std::min(std::max(u, u0), u1);
    return (P + u*Q).norm();
}

//- The first u >= 0 with |P + Q u| <= R (infinity if none).
double firstWithin(const Vec3& P, const Vec3& Q, double R)
{
    const double c = P.squaredNorm() - R*R;
    if (c <= 0) return 0;
    const double a = Q.squaredNorm(), b = P.dot(Q);
    if (!(a > 0) || b >= 0) return std::numeric_limits<double>::infinity();
    const double disc = b*b - a*c;
    if (disc < 0) return std::numeric_limits<double>::infinity();
    // The smaller root, in the form that does not cancel
    return c/(-b + std::sqrt(disc));
}

} // namespace

void SphereSnapshot::findLineTimes(const SphereLines& lines)
{
    // B_j, the earliest time sphere j may leave its line, is at least its
    // own time and, for each sphere k it could meet, the time the lines of
    // the two come within contact; and if k leaves its line at B_k, it
    // moves on at V at most, so it cannot reach j before B_k + D/(2V + |Q|)
    // (D the lines' gap at B_k, Q their relative velocity). Dijkstra's
    // order over these bounds gives the largest B that holds for all: the
    // first sphere to leave its line does so at a contact, which the lines
    // (or a sphere that left its line before it) must have allowed.
    const double V = lines.speedBound, A = lines.accelBound, T = lines.horizon;
    const double eMax = 0.5*A*T*T;
    std::vector<Entry*> all;
    double rMax = 0;
    for (Level& l : levels_)
    {
        for (Entry& e : l.entries)
        {
            all.push_back(&e);
            rMax = std::max(rMax, e.rPlain);
        }
    }
    const std::size_t n = all.size();
    std::vector<std::int32_t> first(n + 1, 0), other;
    if (n == 0) return;
    // Pairs whose lines may come within contact within the horizon, from a
    // grid of the lines' points (their plain radii: the cells are small)
    const double reach = 2*V*T + 2*eMax + margin_;
    const double cut = reach + 2*rMax;
    Vec3 lo = all[0]->p, hi = all[0]->p;
    for (const Entry* e : all)
    {
        lo = lo.cwiseMin(e->p);
        hi = hi.cwiseMax(e->p);
    }
    const CellGrid grid = CellGrid::covering(lo, hi, cut, std::max(64.0, 4.0*static_cast<double>(n)));
    std::vector<std::int32_t> start(grid.cellCount() + 1, 0), cellOf(n), order(n);
    for (std::size_t j = 0; j < n; ++j)
    {
        cellOf[j] = grid.indexOf(all[j]->p);
        ++start[static_cast<std::size_t>(cellOf[j]) + 1];
    }
    for (std::size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
    {
        std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t j = 0; j < n; ++j) order[static_cast<std::size_t>(fill[static_cast<std::size_t>(cellOf[j])]++)] = static_cast<std::int32_t>(j);
    }
    for (std::size_t j = 0; j < n; ++j)
    {
        Entry& ej = *all[j];
        first[j] = static_cast<std::int32_t>(other.size());
        int c0[3], c1[3];
        const Vec3 w = Vec3::Constant(cut*(1 + 1e-12));
        if (!grid.cellRange(ej.p - w, ej.p + w, c0, c1)) continue;
        for (int ix = c0[0]; ix <= c1[0]; ++ix)
        for (int iy = c0[1]; iy <= c1[1]; ++iy)
        {
            const int f0 = grid.index(ix, iy, c0[2]), f1 = grid.index(ix, iy, c1[2]);
            for (std::int32_t q = start[static_cast<std::size_t>(f0)]; q < start[static_cast<std::size_t>(f1) + 1]; ++q)
            {
                const std::int32_t k = order[static_cast<std::size_t>(q)];
                const Entry& ek = *all[static_cast<std::size_t>(k)];
                if (static_cast<std::size_t>(k) == j) continue;
                const Vec3 P = ej.p - ek.p;
                if (P.norm() - ej.rPlain - ek.rPlain >= reach) continue;
                const Vec3 Q = ej.w - ek.w;
                const double R = ej.rPlain + ek.rPlain + margin_ + 2*eMax;
                ej.B = std::min(ej.B, firstWithin(P, Q, R));
                other.push_back(k);
            }
        }
    }
    first[n] = static_cast<std::int32_t>(other.size());
    using Item = std::pair<double, std::int32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (std::size_t j = 0; j < all.size(); ++j) queue.push({all[j]->B, static_cast<std::int32_t>(j)});
    std::vector<char> done(all.size(), 0);
    while (!queue.empty())
    {
        const Item top = queue.top();
        queue.pop();
        const std::size_t k = static_cast<std::size_t>(top.second);
        if (done[k] || top.first > all[k]->B) continue;
        done[k] = 1;
        const Entry& ek = *all[k];
        if (!(ek.B < T)) continue;
        for (std::int32_t q = first[k]; q < first[k + 1]; ++q)
        {
            Entry& ej = *all[static_cast<std::size_t>(other[static_cast<std::size_t>(q)])];
            if (done[static_cast<std::size_t>(other[static_cast<std::size_t>(q)])]) continue;
            const Vec3 P = ej.p - ek.p, Q = ej.w - ek.w;
            const double D = (P + ek.B*Q).norm() - (ej.rPlain + ek.rPlain + margin_ + 2*eMax);
            const double B = ek.B + std::max(D, 0.0)/(2*V + Q.norm());
            if (B < ej.B)
            {
                ej.B = B;
                queue.push({B, other[static_cast<std::size_t>(q)]});
            }
        }
    }
}

double SphereSnapshot::lineTime(std::int64_t id) const
{
    for (const Level& l : levels_)
    {
        for (const Entry& e : l.entries)
        {
            if (e.id == id) return e.B;
        }
    }
    return std::numeric_limits<double>::infinity();
}

int SphereSnapshot::clearLevels
(
    const Vec3& x, const Vec3& v, double a, double r, std::int64_t id,
    double t, double dt, int kMax, double margin
) const
{
    int k = std::min(kMax, 40);
    const double speed = v.norm();
    // Per level: the step and the V-bound's need (as gap() is compared with)
    double Hs[41], needs[41];
    for (int q = 0; q <= k; ++q)
    {
        Hs[q] = std::ldexp(dt, q);
        needs[q] = speed*Hs[q] + 0.5*a*Hs[q]*Hs[q] + margin + V_*(t + Hs[q]);
    }
    // Clear of sphere e for 2^level dt: by the centres alone, or by its line
    const auto clearOf = [&](const Entry& e, int level, bool line)
    {
        const double H = Hs[level], te = t + H;
        if ((x - e.c).norm() - r - e.r >= needs[level]) return true;
        if (!line) return false;
        const double eI = 0.5*a*H*H;
        const double R = r + e.rPlain + margin + eI;
        if (e.B > t)
        {
            // On its line until min(te, B)
            const double s1 = std::min(te, e.B);
            const Vec3 P = x - (e.p + t*e.w), Q = v - e.w;
            if (closest(P, Q, 0, s1 - t) < R + 0.5*A_*s1*s1) return false;
        }
        if (e.B < te)
        {
            // Within V (s - B) of where its line was at B
            const double B = std::max(e.B, 0.0);
            const Vec3 P = x - (e.p + B*e.w);
            const double u0 = std::max(B - t, 0.0);
            if (closest(P, v, u0, H) < R + 0.5*A_*B*B + V_*(te - B)) return false;
        }
        return true;
    };
    for (const Entry& e : extra_)
    {
        while (k > 0 && e.id != id && !clearOf(e, k, false)) --k;
    }
    if (k == 0) return 0;
    visit(x, r, [&] { return needs[k]; }, [&](const Entry& e)
    {
        while (k > 0 && e.id != id && !clearOf(e, k, hasLines_)) --k;
    });
    return k;
}

} // namespace dem
