// Engine::save / Engine::load: the complete state as a binary stream, so that a
// loaded engine continues bit for bit (neighbour list, histories and wall
// contacts included). Native byte order and type sizes.
#include "dem/Engine.hpp"

#include <cstring>
#include <istream>
#include <ostream>
#include <type_traits>

namespace dem {

namespace {

constexpr char magic[8] = {'D', 'E', 'M', 'E', 'N', 'G', '0', '2'};

template<class T>
void put(std::ostream& os, const T& v)
{
    static_assert(std::is_trivially_copyable<T>::value || std::is_same<T, Vec3>::value, "POD only");
    os.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

template<class T>
void get(std::istream& is, T& v)
{
    is.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!is) detail::fail("load: the stream ended early or could not be read");
}

template<class T>
void putVec(std::ostream& os, const std::vector<T>& v)
{
    const std::uint64_t n = v.size();
    put(os, n);
    if (n) os.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n*sizeof(T)));
}

template<class T>
void getVec(std::istream& is, std::vector<T>& v)
{
    std::uint64_t n = 0;
    get(is, n);
    if (n > (std::uint64_t(1) << 40)/sizeof(T)) detail::fail("load: corrupt stream (array of ", n, " entries)");
    v.resize(n);
    if (n) is.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n*sizeof(T)));
    if (!is) detail::fail("load: the stream ended early or could not be read");
}

void putStr(std::ostream& os, const std::string& s)
{
    putVec(os, std::vector<char>(s.begin(), s.end()));
}

std::string getStr(std::istream& is)
{
    std::vector<char> c;
    getVec(is, c);
    return std::string(c.begin(), c.end());
}

} // namespace

void Engine::save(std::ostream& os) const
{
    if (nOwned_ != x_.size())
        detail::fail("save: the engine holds ", x_.size() - nOwned_, " ghosts; replace them by none"
            " (setGhosts({})) before saving: ghosts belong to the neighbouring domains");
    os.write(magic, sizeof(magic));

    // Settings.
    put(os, settings_.skin);
    put(os, settings_.maxOverlapRatio);
    put(os, settings_.wallSmoothAngleDeg);
    put(os, settings_.sortParticles);
    // member by member: the struct's padding bytes are undefined
    put(os, settings_.timeStep.rayleighFraction);
    put(os, settings_.timeStep.stepsPerContact);
    put(os, settings_.timeStep.impactSpeed);
    put(os, settings_.timeStep.warnOnly);

    // Materials and pairs.
    const std::int32_t nm = materials_.size();
    put(os, nm);
    for (int m = 0; m < nm; ++m)
    {
        putStr(os, materials_[m].name);
        put(os, materials_[m].youngsModulus);
        put(os, materials_[m].poissonRatio);
        put(os, materials_[m].density);
    }
    for (int a = 0; a < nm; ++a)
    {
        for (int b = a; b < nm; ++b)
        {
            const char has = materials_.hasPair(a, b) ? 1 : 0;
            put(os, has);
            if (has) put(os, materials_.pair(a, b));
        }
    }

    // Walls (current triangle positions).
    const std::uint64_t np = walls_.nPatches();
    put(os, np);
    for (const WallPatch& p : walls_.patches)
    {
        putStr(os, p.name);
        put(os, p.material);
        put(os, p.velocity);
        put(os, p.displacement);
    }
    putVec(os, walls_.a);
    putVec(os, walls_.b);
    putVec(os, walls_.c);
    putVec(os, walls_.normal);
    putVec(os, walls_.patchOf);
    putVec(os, walls_.faceOf);
    const char wallsFinal = walls_.finalized() ? 1 : 0;
    put(os, wallsFinal);

    // Scalars.
    put(os, gravity_);
    put(os, dt_);
    put(os, time_);
    put(os, stepCount_);
    put(os, dtChecked_);
    put(os, forcesValid_);
    put(os, nextId_);
    put(os, nextContactId_);
    put(os, listValid_);
    put(os, buildOrigin_);
    put(os, skin_);
    put(os, maxDisp2_);
    put(os, buildTolerance_);
    put(os, builds_);

    // Particles.
    putVec(os, x_); putVec(os, v_); putVec(os, w_); putVec(os, f_); putVec(os, t_);
    putVec(os, fExt_); putVec(os, tExt_);
    putVec(os, r_); putVec(os, invMass_); putVec(os, id_); putVec(os, mat_);
    putVec(os, xBuild_); putVec(os, nbCount_);

    // Lists, histories, wall contacts.
    putVec(os, nb_);
    putVec(os, wallList_);
    putVec(os, pending_);
    putVec(os, pendingById_);
    put(os, idStride_);
    putVec(os, wallDispAtBuild_);
    putVec(os, contacts_);
    putVec(os, contactXi_);
    putVec(os, ended_);
    putVec(os, pendingEnded_);
    if (!os) detail::fail("save: writing the stream failed");
}

void Engine::load(std::istream& is)
{
    char m[sizeof(magic)];
    is.read(m, sizeof(m));
    if (!is || std::memcmp(m, magic, sizeof(magic)) != 0)
        detail::fail("load: the stream is not a dem::Engine state (bad header)");

    Engine e;
    // Settings of the caller that the state does not hold: whether particles
    // touch each other (a one-way run has no pair of particle materials) and
    // the names its messages give the settings
    e.settings_.particleCollisions = settings_.particleCollisions;
    e.settings_.names = settings_.names;
    get(is, e.settings_.skin);
    get(is, e.settings_.maxOverlapRatio);
    get(is, e.settings_.wallSmoothAngleDeg);
    get(is, e.settings_.sortParticles);
    get(is, e.settings_.timeStep.rayleighFraction);
    get(is, e.settings_.timeStep.stepsPerContact);
    get(is, e.settings_.timeStep.impactSpeed);
    get(is, e.settings_.timeStep.warnOnly);

    std::int32_t nm = 0;
    get(is, nm);
    for (int k = 0; k < nm; ++k)
    {
        Material mat;
        mat.name = getStr(is);
        get(is, mat.youngsModulus);
        get(is, mat.poissonRatio);
        get(is, mat.density);
        e.materials_.add(mat);
    }
    for (int a = 0; a < nm; ++a)
    {
        for (int b = a; b < nm; ++b)
        {
            char has = 0;
            get(is, has);
            if (has)
            {
                PairProperties p;
                get(is, p);
                e.materials_.setPair(a, b, p);
            }
        }
    }

    std::uint64_t np = 0;
    get(is, np);
    e.walls_.patches.resize(np);
    for (WallPatch& p : e.walls_.patches)
    {
        p.name = getStr(is);
        get(is, p.material);
        get(is, p.velocity);
        get(is, p.displacement);
    }
    getVec(is, e.walls_.a);
    getVec(is, e.walls_.b);
    getVec(is, e.walls_.c);
    getVec(is, e.walls_.normal);
    getVec(is, e.walls_.patchOf);
    getVec(is, e.walls_.faceOf);
    char wallsFinal = 0;
    get(is, wallsFinal);
    if (wallsFinal) e.walls_.finalize(e.settings_.wallSmoothAngleDeg*contact::pi/180);

    get(is, e.gravity_);
    get(is, e.dt_);
    get(is, e.time_);
    get(is, e.stepCount_);
    get(is, e.dtChecked_);
    get(is, e.forcesValid_);
    get(is, e.nextId_);
    get(is, e.nextContactId_);
    get(is, e.listValid_);
    get(is, e.buildOrigin_);
    get(is, e.skin_);
    get(is, e.maxDisp2_);
    get(is, e.buildTolerance_);
    get(is, e.builds_);

    getVec(is, e.x_); getVec(is, e.v_); getVec(is, e.w_); getVec(is, e.f_); getVec(is, e.t_);
    getVec(is, e.fExt_); getVec(is, e.tExt_);
    getVec(is, e.r_); getVec(is, e.invMass_); getVec(is, e.id_); getVec(is, e.mat_);
    getVec(is, e.xBuild_); getVec(is, e.nbCount_);

    getVec(is, e.nb_);
    getVec(is, e.wallList_);
    getVec(is, e.pending_);
    getVec(is, e.pendingById_);
    get(is, e.idStride_);
    getVec(is, e.wallDispAtBuild_);
    getVec(is, e.contacts_);
    getVec(is, e.contactXi_);
    getVec(is, e.ended_);
    getVec(is, e.pendingEnded_);

    // Keep what is not part of the state; the registered arrays start again
    // from their initial values.
    e.nOwned_ = e.x_.size();
    e.warn_ = warn_;
    e.observers_ = observers_;
    e.beforeForces_ = beforeForces_;
    e.reorderHook_ = reorderHook_;
    e.sortKey_ = sortKey_;
    e.arrays_ = std::move(arrays_);
    // Multirate: the foreign surfaces and the registered arrays stay; the
    // wall grid is built again for the loaded walls
    e.mr_ = std::move(mr_);
    e.mr_.active = false;
    e.mr_.planned = false;
    e.mr_.partial = false;
    e.mr_.bucketsValid = false;
    e.mr_.builtCap = 0;
    for (const auto& a : e.arrays_)
    {
        a->resize(0);
        a->resize(e.x_.size());
    }
    *this = std::move(e);
}

} // namespace dem
