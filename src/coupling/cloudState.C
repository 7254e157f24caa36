/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).
\*---------------------------------------------------------------------------*/

#include "cloudState.H"
#include "IFstream.H"
#include "OFstream.H"
#include "Time.H"

#include <fstream>
#include <map>
#include <set>
#include <sstream>

using namespace Foam;

namespace
{

//- The first line of a state file (its format version)
const std::string stateTag = "demCloud state 4";

//- The number of processors of this run (1 when serial)
label nProcsNow()
{
    return Pstream::parRun() ? Pstream::nProcs() : 1;
}

//- The keywords of a dictionary with their values, sub-dictionaries flattened
//  into a/b/c paths
void flatten
(
    const dictionary& d,
    const word& prefix,
    std::map<std::string, std::pair<std::string, std::string>>& out
)
{
    for (const entry& e : d)
    {
        const word key = prefix.empty() ? word(e.keyword()) : word(prefix/e.keyword());
        if (e.isDict())
        {
            flatten(e.dict(), key, out);
        }
        else
        {
            // Compared with all digits, shown with 12 where they tell
            // the values apart
            OStringStream full, shown;
            full.precision(17);
            shown.precision(12);
            const ITstream& is = e.stream();
            forAll(is, i)
            {
                if (i) { full << ' '; shown << ' '; }
                full << is[i];
                shown << is[i];
            }
            out[key] = {full.str(), shown.str()};
        }
    }
}

//- Write to a temporary name beside f, then rename it to f
template<class Write>
void writeThenRename(const fileName& f, Write write)
{
    const fileName tmp = f + ".writing";
    {
        std::ofstream os(tmp, std::ios::binary);
        write(os);
        os.flush();
        if (!os)
        {
            FatalErrorInFunction
                << "Could not write " << tmp << " (disk full?)"
                << exit(FatalError);
        }
    }
    if (!Foam::mv(tmp, f))
    {
        FatalErrorInFunction
            << "Could not rename " << tmp << " to " << f << exit(FatalError);
    }
}


//- Digits of the book-keeping numbers (a double written and read back)
constexpr int exactDigits = 17;

} // End anonymous namespace


fileName cloudState::file(const word& timeName) const
{
    return mesh_.time().path()/timeName/"uniform"/"demCloud"/"state";
}


bool cloudState::found() const
{
    const Time& rt = mesh_.time();
    const fileName f = file(rt.timeName());
    if (!isFile(f))
    {
        const fileName particles = rt.path()/rt.timeName()/"lagrangian"/"demCloud";
        if (isDir(particles))
        {
            word previous;
            const instantList times = rt.times();
            for (label i = times.size() - 1; i >= 0 && previous.empty(); --i)
            {
                if
                (
                    times[i].value() < rt.value()
                 && isFile(file(times[i].name()))
                )
                {
                    previous = times[i].name();
                }
            }
            FatalErrorInFunction
                << "Time " << rt.timeName() << " has particles (" << particles
                << ") but no demCloud restart state " << f << nl
                << "    Its write was interrupted, or the state was removed."
                << nl << "    Restart from "
                << (previous.empty() ? word("an earlier time") : previous)
                << " (system/controlDict: startFrom startTime; startTime "
                << (previous.empty() ? word("...") : previous) << ";), or"
                << " remove " << particles.path() << " to start"
                << " the particles afresh" << exit(FatalError);
        }
        return false;
    }

    std::ifstream is(f, std::ios::binary);
    std::string tag, word1;
    std::getline(is, tag);
    label nProcs = -1, procNo = -1;
    is >> word1 >> nProcs >> procNo;
    if (tag != stateTag || word1 != "processors")
    {
        FatalErrorInFunction
            << "File " << f << " is not a demCloud restart state of this"
            << " version ('" << tag.c_str() << "', this build reads '"
            << stateTag.c_str() << "')" << nl
            << "    Remove " << f.path() << " and "
            << f.path().path().path()/"lagrangian" << " to start the"
            << " particles afresh" << exit(FatalError);
    }
    if (nProcs != nProcsNow())
    {
        if (!Pstream::parRun())
        {
            FatalErrorInFunction
                << "File " << f << " is processor " << procNo << "'s part of"
                << " the restart state of a run on " << nProcs
                << " processors: reconstructPar copies processor0/"
                << rt.timeName() << "/uniform, so it holds processor "
                << procNo << "'s particles only" << nl
                << "    Restart the decomposed case on " << nProcs
                << " processors (mpirun -np " << nProcs << " "
                << rt.controlDict().get<word>("application") << " -parallel),"
                << " or remove " << f.path() << " and "
                << f.path().path().path()/"lagrangian" << " to start the"
                << " particles afresh" << exit(FatalError);
        }
        FatalErrorInFunction
            << "File " << f << " is the restart state of processor " << procNo
            << " of a run on " << nProcs << " processors; this run has "
            << nProcsNow() << nl
            << "    Restart with the decomposition the state was written"
            << " with (" << nProcs << " processors), or reconstructPar and"
            << " decomposePar the fields and remove the processors' "
            << rt.timeName() << "/uniform/demCloud and lagrangian folders to"
            << " start the particles afresh" << exit(FatalError);
    }
    return true;
}


void cloudState::read(const parts& p) const
{
    const fileName f = file(mesh_.time().timeName());
    Info<< "demCloud: restarting from " << f << endl;
    std::ifstream is(f, std::ios::binary);
    std::string tag, line;
    std::getline(is, tag);
    std::getline(is, line);   // processors N n
    compareDictionary(p.dict);

    // The engine: the state's particles under the dictionary's setup
    const std::vector<dem::StateDifference> diff = p.engine.restore(is);
    {
        OStringStream refused;
        for (const dem::StateDifference& d : diff)
        {
            if (d.refused)
            {
                refused
                    << nl << "    " << d.what.c_str() << ": "
                    << d.saved.c_str() << " in the state, "
                    << d.given.c_str() << " now";
            }
        }
        List<string> all(Pstream::nProcs());
        all[Pstream::myProcNo()] = refused.str();
        Pstream::gatherList(all);
        Pstream::scatterList(all);
        std::set<std::string> lines;
        for (const string& a : all)
        {
            std::istringstream ls(a);
            std::string l;
            while (std::getline(ls, l))
            {
                if (!l.empty()) lines.insert(l);
            }
        }
        if (!lines.empty())
        {
            std::string msg;
            for (const std::string& l : lines) msg += "\n" + l;
            FatalIOErrorInFunction(p.dict)
                << "The restart state " << f << " does not allow these"
                << " changes in " << p.dict.name() << " (or in the case's"
                << " walls):" << msg.c_str() << nl
                << "    The particles present are made of these materials,"
                << " and the wall contacts refer to these walls." << nl
                << "    Undo the changes, or remove "
                << f.path() << " and " << f.path().path().path()/"lagrangian"
                << " to start the particles afresh (nothing was written)"
                << exit(FatalIOError);
        }
        if (!diff.empty())
        {
            Info<< "demCloud: restart: the particles take:" << nl;
            for (const dem::StateDifference& d : diff)
            {
                Info<< "    " << d.what.c_str() << ": " << d.saved.c_str()
                    << " -> " << d.given.c_str() << nl;
            }
            Info<< endl;
        }
    }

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

    // The injectors, by name
    label nInjectors = 0;
    {
        std::getline(is, line);
        std::istringstream ls(line);
        std::string w;
        ls >> w >> nInjectors;
    }
    wordHashSet read;
    for (label k = 0; k < nInjectors && is; ++k)
    {
        std::getline(is, line);
        std::istringstream ls(line);
        std::string name, type;
        ls >> name >> type;
        bool known = false;
        forAll(p.injectors, i)
        {
            particleInjector& inj = p.injectors[i];
            if (inj.name() == name)
            {
                known = true;
                read.insert(name);
                if (type == inj.type())
                {
                    inj.readState(ls);
                }
                else
                {
                    Info<< "demCloud: restart: injector " << name.c_str()
                        << " was of type " << type.c_str() << ", now "
                        << inj.type() << ": it starts afresh" << endl;
                }
            }
        }
        if (!known)
        {
            Info<< "demCloud: restart: injector " << name.c_str() << " of the"
                << " state is not in " << p.dict.name() << ": it no"
                << " longer injects" << endl;
        }
    }
    forAll(p.injectors, i)
    {
        if (!read.found(p.injectors[i].name()))
        {
            Info<< "demCloud: restart: injector " << p.injectors[i].name()
                << " is new: it starts at the restart time" << endl;
        }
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


void cloudState::compareDictionary(const dictionary& dict) const
{
    const fileName f = file(mesh_.time().timeName()).path()/"demProperties";
    if (!isFile(f))
    {
        return;
    }
    IFstream is(f);
    const dictionary saved(is);
    std::map<std::string, std::pair<std::string, std::string>> a, b;
    flatten(saved, word::null, a);
    flatten(dict, word::null, b);
    // "old -> new", with all digits where 12 do not tell them apart
    auto change = [](const std::pair<std::string, std::string>& x,
                     const std::pair<std::string, std::string>& y)
    {
        return x.second != y.second
          ? x.second + " -> " + y.second : x.first + " -> " + y.first;
    };
    DynamicList<string> lines;
    for (const auto& kv : a)
    {
        const auto it = b.find(kv.first);
        if (it == b.end())
        {
            lines.append(kv.first + ": " + kv.second.second + " -> (removed)");
        }
        else if (it->second.first != kv.second.first)
        {
            lines.append(kv.first + ": " + change(kv.second, it->second));
        }
    }
    for (const auto& kv : b)
    {
        if (!a.count(kv.first))
        {
            lines.append(kv.first + ": (new) -> " + kv.second.second);
        }
    }
    if (lines.size())
    {
        Info<< "demCloud: restart: " << fileName(dict.name()).name()
            << " differs from the one the state was written with ("
            << f << "):" << nl;
        for (const string& l : lines)
        {
            Info<< "    " << l.c_str() << nl;
        }
        Info<< endl;
    }
}


void cloudState::write(const parts& p) const
{
    const fileName f = file(mesh_.time().timeName());
    mkDir(f.path());
    writeThenRename
    (
        f.path()/"demProperties",
        [&p](std::ofstream& fs)
        {
            OStringStream os;
            p.dict.writeEntries(os);
            fs << "// constant/demProperties as the restart state beside it"
               << " was written with\n" << os.str();
        }
    );
    writeThenRename
    (
        f,
        [&p](std::ofstream& os)
        {
            os << stateTag << "\n";
            os << "processors " << nProcsNow() << " " << Pstream::myProcNo()
               << "\n";
            p.engine.save(os);
            os << "\n";
            os.precision(exactDigits);
            const cloudReport::massTotals& t = p.totals;
            os << t.massInjected << " " << t.massLeft << " " << t.nInjected
               << " " << t.nLeft;
            forAll(t.massLeftPatch, i) os << " " << t.massLeftPatch[i];
            os << "\n";
            const std::size_t n = p.engine.ownedCount();
            os << n;
            for (std::size_t i = 0; i < n; ++i) os << " " << p.cells.cell(i);
            os << "\n";
            os << "injectors " << p.injectors.size() << "\n";
            forAll(p.injectors, i)
            {
                os << p.injectors[i].name() << " " << p.injectors[i].type()
                   << " ";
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
    );
}


// ************************************************************************* //
