/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "carrierChecks.H"
#include "error.H"
#include "OSspecific.H"

#include <cfenv>
#include <cmath>
#include <csignal>
#include <fstream>
#include <string>
#include <vector>

using namespace Foam;

namespace
{

template<class Type>
bool allFinite(const Type& v)
{
    for (direction d = 0; d < pTraits<Type>::nComponents; ++d)
    {
        if (!std::isfinite(component(v, d))) return false;
    }
    return true;
}


//- Where the first value that is not finite is: a cell, a boundary face
struct place
{
    label cell = -1;
    label patch = -1;
    label face = -1;
};


template<class Type>
label countNonFinite
(
    const GeometricField<Type, fvPatchField, volMesh>& f,
    bool cells,
    place& w
)
{
    label n = 0;
    if (cells)
    {
        const Field<Type>& fi = f.primitiveField();
        forAll(fi, c)
        {
            if (!allFinite(fi[c]))
            {
                if (w.cell < 0) w.cell = c;
                ++n;
            }
        }
    }
    forAll(f.boundaryField(), pi)
    {
        const fvPatchField<Type>& pf = f.boundaryField()[pi];
        forAll(pf, fi)
        {
            if (!allFinite(pf[fi]))
            {
                if (w.patch < 0)
                {
                    w.patch = pi;
                    w.face = fi;
                }
                ++n;
            }
        }
    }
    return n;
}


template<class Type>
void check
(
    const GeometricField<Type, fvPatchField, volMesh>& f,
    bool cells,
    carrierChecks::stage s,
    const string& what
)
{
    place w;
    const label nLocal = countNonFinite(f, cells, w);
    if (returnReduce(nLocal, sumOp<label>()) == 0 || nLocal == 0)
    {
        return;   // none, or another processor stops the run
    }
    const fvMesh& mesh = f.mesh();
    const Time& runTime = mesh.time();
    const fileName file(runTime.timeName()/f.name());
    OSstream& os = FatalErrorInFunction;
    os  << "The gas field " << f.name() << " is not finite " << what.c_str()
        << " (time " << runTime.timeName() << "): " << nLocal
        << " value(s) not finite";
    if (Pstream::parRun())
    {
        os  << " on processor " << Pstream::myProcNo();
    }
    os  << nl;
    if (w.patch >= 0)
    {
        const fvPatchField<Type>& pf = f.boundaryField()[w.patch];
        os  << "    boundary patch '" << pf.patch().name() << "' face "
            << w.face << " at " << pf.patch().Cf()[w.face] << ": "
            << pf[w.face] << " (boundary condition " << pf.type() << ")"
            << nl;
    }
    if (w.cell >= 0)
    {
        os  << "    cell " << w.cell << " at " << mesh.C()[w.cell] << ": "
            << f.primitiveField()[w.cell] << nl;
    }
    if (s == carrierChecks::stage::read)
    {
        os  << "    Correct " << file << ": every value of its"
            << " internalField (cell i is entry i of the list) and of its"
            << " boundaryField must be a finite number" << nl;
    }
    else if (w.patch >= 0)
    {
        os  << "    The boundary condition of patch '"
            << f.boundaryField()[w.patch].patch().name() << "' ("
            << f.boundaryField()[w.patch].type() << ") gives a value that"
            << " is not finite: correct it (its value, table or"
            << " coefficients) in the start time's " << f.name() << nl;
    }
    else
    {
        os  << "    The carrier flow diverged: reduce deltaT or maxCo in"
            << " system/controlDict, or check the boundary conditions and"
            << " system/fvSchemes" << nl;
    }
    os  << "    Nothing was written for time " << runTime.timeName()
        << "; the times written before are intact" << exit(FatalError);
}


//- The entry of a field file's list at line 'line' (1-based): the cell of
//  an internalField list, or the patch whose values hold it
string entryOfLine(const fileName& file, label line)
{
    std::ifstream is(file);
    std::vector<std::string> lines;
    for (std::string l; std::getline(is, l);) lines.push_back(l);
    if (line < 1 || line > label(lines.size()))
    {
        return "";
    }
    const auto trim = [](const std::string& s)
    {
        const auto a = s.find_first_not_of(" \t\r");
        const auto b = s.find_last_not_of(" \t\r");
        return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
    };
    // The keyword above the line: internalField, or a patch of boundaryField
    label internal = -1;
    label boundary = -1;
    for (label k = line - 1; k >= 0; --k)
    {
        const std::string t = trim(lines[k]);
        if (boundary < 0 && t.rfind("boundaryField", 0) == 0) boundary = k;
        if (t.rfind("internalField", 0) == 0)
        {
            internal = k;
            break;
        }
    }
    if (internal >= 0 && boundary < 0)
    {
        // One entry per line after the line holding the list's '('
        for (label k = internal; k < line - 1; ++k)
        {
            const std::string t = trim(lines[k]);
            if (t == "(" || (k > internal && !t.empty() && t.back() == '('))
            {
                const label entry = line - 1 - (k + 1);
                if (entry >= 0)
                {
                    return "entry " + std::to_string(entry)
                        + " of the internalField list (cell "
                        + std::to_string(entry) + ")";
                }
                break;
            }
        }
        return "the internalField";
    }
    if (boundary >= 0)
    {
        // The nearest patch name above: a word alone on its line before '{'
        for (label k = line - 2; k > boundary; --k)
        {
            if (trim(lines[k + 1]) == "{" || trim(lines[k]).find('{') != std::string::npos)
            {
                std::string name = trim(lines[k]);
                const auto brace = name.find('{');
                if (brace != std::string::npos) name = trim(name.substr(0, brace));
                if (!name.empty() && name != "{" && name.find(' ') == std::string::npos)
                {
                    return "the boundaryField entry of patch '" + name + "'";
                }
            }
        }
        return "the boundaryField";
    }
    return "";
}


// Floating-point exceptions

const volVectorField* watchedU = nullptr;
const volScalarField* watchedP = nullptr;
const char* stageName = "setting up the run";
struct sigaction previousAction;
bool handlerInstalled = false;


template<class Type>
void describe(const GeometricField<Type, fvPatchField, volMesh>* f)
{
    if (!f) return;
    place bad;
    place big;
    scalar magBig = -1;
    const Field<Type>& fi = f->primitiveField();
    forAll(fi, c)
    {
        if (!allFinite(fi[c]))
        {
            if (bad.cell < 0) bad.cell = c;
        }
        else if (cmptMax(cmptMag(fi[c])) > magBig)
        {
            magBig = cmptMax(cmptMag(fi[c]));   // no overflow, unlike mag
            big = place();
            big.cell = c;
        }
    }
    forAll(f->boundaryField(), pi)
    {
        const fvPatchField<Type>& pf = f->boundaryField()[pi];
        forAll(pf, k)
        {
            if (!allFinite(pf[k]))
            {
                if (bad.patch < 0)
                {
                    bad.patch = pi;
                    bad.face = k;
                }
            }
            else if (cmptMax(cmptMag(pf[k])) > magBig)
            {
                magBig = cmptMax(cmptMag(pf[k]));
                big = place();
                big.patch = pi;
                big.face = k;
            }
        }
    }
    const fvMesh& mesh = f->mesh();
    const auto at = [&](const place& w)
    {
        if (w.patch >= 0)
        {
            const fvPatchField<Type>& pf = f->boundaryField()[w.patch];
            Perr<< "boundary patch '" << pf.patch().name() << "' face " << w.face
                << " at " << pf.patch().Cf()[w.face] << " (boundary condition "
                << pf.type() << "): " << pf[w.face];
        }
        else
        {
            Perr<< "cell " << w.cell << " at " << mesh.C()[w.cell] << ": "
                << fi[w.cell];
        }
    };
    if (bad.cell >= 0 || bad.patch >= 0)
    {
        Perr<< "    " << f->name() << " is not finite at ";
        at(bad);
        Perr<< nl;
    }
    if (magBig >= 0)
    {
        Perr<< "    largest " << f->name() << " (largest component) at ";
        at(big);
        Perr<< nl;
    }
}


void fpeHandler(int sig)
{
    // The report compares values: no trap while it runs
    std::feclearexcept(FE_ALL_EXCEPT);
    fedisableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);

    const std::string stage(stageName);
    Perr<< nl << "--> demErosionFoam: floating-point exception (FOAM_SIGFPE:"
        << " a NaN or an infinity was produced, or a value overflowed) while "
        << stage.c_str();
    if (watchedU)
    {
        Perr<< ", time " << watchedU->mesh().time().timeName();
    }
    Perr<< nl;
    if (stage.find("reading") != std::string::npos)
    {
        Perr<< "    A value of the field file read last (the last 'Reading"
            << " field' line above) is not a number or overflows a double"
            << " (1e400, say): correct it" << nl;
    }
    else
    {
        describe(watchedU);
        describe(watchedP);
        Perr<< "    A boundary condition that gives a value that is not"
            << " finite or huge (the largest value above shows where):"
            << " correct it in the start time's U or p; a diverging flow:"
            << " reduce deltaT or maxCo in system/controlDict" << nl;
    }
    Perr<< "    Nothing was written for this time; the times written before"
        << " are intact" << nl << endl;

    // OpenFOAM's handler: the stack, then the default action
    sigaction(SIGFPE, &previousAction, nullptr);
    if
    (
        previousAction.sa_handler != SIG_DFL
     && previousAction.sa_handler != SIG_IGN
     && previousAction.sa_handler != nullptr
    )
    {
        previousAction.sa_handler(sig);
    }
    std::raise(sig);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

template<class FieldType>
autoPtr<FieldType> carrierChecks::read(const IOobject& io, const fvMesh& mesh)
{
    setStage("reading the fields of the start time");
    const bool prev = FatalIOError.throwExceptions();
    autoPtr<FieldType> f;
    try
    {
        f.reset(new FieldType(io, mesh));
    }
    catch (const IOerror& e)
    {
        FatalIOError.throwExceptions(prev);
        const string msg = e.message();
        const bool notANumber =
            msg.find("expected scalar") != string::npos
         || msg.find("Bad token") != string::npos
         || msg.find("Wrong token type") != string::npos;
        if (!notANumber)
        {
            IOerror err(e);
            err.throwExceptions(false);
            err.exit();
        }
        const fileName file(e.ioFileName());
        const label line = e.ioStartLineNumber();
        const string entry = entryOfLine(file, line);
        FatalErrorInFunction
            << "The gas field " << io.name() << " of " << file << " holds a"
            << " value that is not a finite number at line " << line
            << (entry.empty() ? "" : ", ") << entry.c_str() << nl
            << "    (" << msg.c_str() << ")" << nl
            << "    Correct that value: every value of the internalField and"
            << " of the boundaryField must be a finite number ('nan', 'inf'"
            << " and values beyond 1e308 are not)" << nl
            << "    Nothing was written" << exit(FatalError);
    }
    FatalIOError.throwExceptions(prev);
    finite(f(), stage::read, "as read from " + io.time().timeName()/io.name());
    return f;
}


template autoPtr<volScalarField>
carrierChecks::read<volScalarField>(const IOobject&, const fvMesh&);
template autoPtr<volVectorField>
carrierChecks::read<volVectorField>(const IOobject&, const fvMesh&);


void carrierChecks::finite(const volScalarField& f, stage s, const string& what)
{
    check(f, true, s, what);
}


void carrierChecks::finite(const volVectorField& f, stage s, const string& what)
{
    check(f, true, s, what);
}


void carrierChecks::finiteBoundary(const volScalarField& f, const string& what)
{
    check(f, false, stage::solved, what);
}


void carrierChecks::finiteBoundary(const volVectorField& f, const string& what)
{
    check(f, false, stage::solved, what);
}


void carrierChecks::watch(const volVectorField* U, const volScalarField* p)
{
    watchedU = U;
    watchedP = p;
    if (handlerInstalled)
    {
        return;
    }
    // Only where OpenFOAM traps floating-point exceptions (FOAM_SIGFPE)
    struct sigaction current;
    sigaction(SIGFPE, nullptr, &current);
    if (current.sa_handler == SIG_DFL || current.sa_handler == SIG_IGN)
    {
        return;
    }
    struct sigaction action;
    action.sa_handler = fpeHandler;
    action.sa_flags = SA_NODEFER;
    sigemptyset(&action.sa_mask);
    if (sigaction(SIGFPE, &action, &previousAction) == 0)
    {
        handlerInstalled = true;
    }
}


void carrierChecks::setStage(const char* what)
{
    stageName = what;
}


// ************************************************************************* //
