/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "cloudState.H"

#include <fstream>
#include <sstream>

using namespace Foam;

namespace
{

//- The first line of a state file (its format version)
const std::string stateTag = "demCloud state 3";

//- Digits of the book-keeping numbers (a double written and read back)
constexpr int exactDigits = 17;

} // End anonymous namespace


fileName cloudState::file(const word& timeName) const
{
    return mesh_.time().path()/timeName/"uniform"/"demCloud"/"state";
}


void cloudState::read(const parts& p) const
{
    const fileName f = file(mesh_.time().timeName());
    Info<< "demCloud: restarting from " << f << endl;
    std::ifstream is(f, std::ios::binary);
    std::string tag;
    std::getline(is, tag);
    if (tag != stateTag)
    {
        FatalErrorInFunction
            << "File " << f << " is not a demCloud restart state ('"
            << tag.c_str() << "'); remove it to start the particles afresh"
            << exit(FatalError);
    }
    p.engine.load(is);
    std::string line;
    std::getline(is, line);   // end of the engine block
    std::getline(is, line);
    {
        std::istringstream ls(line);
        cloudReport::massTotals& t = p.totals;
        ls >> t.massInjected >> t.massLeft >> t.nInjected >> t.nLeft;
        forAll(t.massLeftPatch, i) ls >> t.massLeftPatch[i];
    }
    std::size_t nCells = 0;
    {
        std::getline(is, line);
        std::istringstream ls(line);
        ls >> nCells;
        if (nCells == p.engine.ownedCount())
        {
            for (std::size_t i = 0; i < nCells; ++i)
            {
                label c = -1;
                ls >> c;
                p.cells.setCell(i, c);
            }
        }
    }
    forAll(p.injectors, i)
    {
        std::getline(is, line);
        std::istringstream ls(line);
        p.injectors[i].readState(ls);
    }
    p.erosion.readState(is);
    if (!is)
    {
        FatalErrorInFunction
            << "Could not read the demCloud restart state " << f
            << exit(FatalError);
    }
    if (p.dispersion && !p.dispersion->readState(is, p.engine.ownedCount()))
    {
        Info<< "demCloud: " << f << " holds no eddies of turbulent"
            << " dispersion: every particle draws a new one at its next step"
            << endl;
    }
    if (nCells != p.engine.ownedCount())
    {
        FatalErrorInFunction
            << "The demCloud restart state " << f << " holds "
            << p.engine.ownedCount() << " particles but " << label(nCells)
            << " cells" << exit(FatalError);
    }
}


void cloudState::write(const parts& p) const
{
    const fileName f = file(mesh_.time().timeName());
    mkDir(f.path());
    std::ofstream os(f, std::ios::binary);
    os << stateTag << "\n";
    p.engine.save(os);
    os << "\n";
    os.precision(exactDigits);
    const cloudReport::massTotals& t = p.totals;
    os << t.massInjected << " " << t.massLeft << " " << t.nInjected << " "
       << t.nLeft;
    forAll(t.massLeftPatch, i) os << " " << t.massLeftPatch[i];
    os << "\n";
    const std::size_t n = p.engine.ownedCount();
    os << n;
    for (std::size_t i = 0; i < n; ++i) os << " " << p.cells.cell(i);
    os << "\n";
    forAll(p.injectors, i)
    {
        p.injectors[i].writeState(os);
        os << "\n";
    }
    p.erosion.writeState(os);
    if (p.dispersion)
    {
        os << "\n";
        p.dispersion->writeState(os, n);
    }
}


// ************************************************************************* //
