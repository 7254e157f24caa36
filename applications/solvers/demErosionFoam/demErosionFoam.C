/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles
    (shear impact energy model, SIEM, with Finnie's model beside it).

    This file is part of demErosionFoam, built on OpenFOAM v1912.
    License: GNU General Public License v3 or later (see COPYING).

Application
    demErosionFoam

Description
    Transient incompressible PIMPLE solver for a carrier gas with a void
    fraction alpha.<continuousPhase> (default alpha.air), written in the
    phase-weighted form that the particle coupling needs:

        d(alpha)/dt + div(alpha U) = 0
        d(alpha U)/dt + div(alpha U U) - div(alpha tau)
            = -alpha grad(p) + alpha g + (particle momentum source)  (model A)
            = -grad(p) + g + (particle momentum source)              (model B)

    (coupling/formulation in constant/demProperties; doc/physics.md 4.1).

    p is the kinematic pressure [m2/s2]. The carrier's turbulence comes from
    OpenFOAM's phase-weighted incompressible models (constant/turbulenceProperties).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "pimpleControl.H"
#include "demCloud.H"
#include "regimeAdvisor.H"
#include "carrierChecks.H"
#include "cellFaces.H"
#include "heapSettings.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    // Before the first field: the heap kept (heapSettings.H)
    heapSettings::keep();

    argList::addNote
    (
        "CFD-DEM solver for wall erosion by solid particles in a carrier gas"
        " (transient, incompressible, PIMPLE)."
    );

    argList::addBoolOption
    (
        "advise",
        "Print the case's regime (Stokes number, loading, volume fraction,"
        " collision and contact times, expected particle-steps) and the"
        " models it needs, then stop (doc/advisor.md)"
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"

    if (args.found("advise"))
    {
        #include "advise.H"
        return 0;
    }
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        if (cloud.valid() && adjustTimeStep)
        {
            // maxCo also keeps the particles within one cell per CFD step
            CoNum = max
            (
                CoNum,
                maxCo*cloud->courantNumber()/demCloud::maxParticleCourant
            );
        }
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        if (solveCarrier)
        {
            carrierTransport.correct();
        }
        alphaPhic0 = alphaPhic;

        if (cloud.valid())
        {
            carrierChecks::setStage("moving the particles (demCloud)");
            cloud->evolve();
            alphacf = fvc::interpolate(alphac);
            alphaPhic = alphacf*phi;
        }

        // --- Pressure-velocity PIMPLE corrector loop (none on a frozen
        // carrier: coupling/solveCarrier off)
        while (solveCarrier && pimple.loop())
        {
            carrierChecks::setStage
            (
                "assembling and solving the gas momentum equation (U)"
            );
            #include "UEqn.H"

            // --- Pressure corrector loop
            while (pimple.correct())
            {
                carrierChecks::setStage("solving the pressure equation (p)");
                if (faceMomentum)
                {
                    #include "pEqnFace.H"
                }
                else
                {
                    #include "pEqn.H"
                }
            }

            if (pimple.turbCorr())
            {
                carrierChecks::setStage("correcting the turbulence model");
                turbulence->correct();
            }
        }

        #include "checkSolution.H"
        carrierChecks::setStage("writing the results");

        // erosion/statistics/stopAt met: write this time and end
        const bool stopNow = cloud.valid() && cloud->stopRequested();
        const bool cloudWrites =
            cloud.valid() && (runTime.writeTime() || stopNow);
        if (cloudWrites)
        {
            cloud->write();
        }

        if (stopNow)
        {
            runTime.writeAndEnd();
        }
        else
        {
            runTime.write();
        }

        if (cloudWrites)
        {
            // Last: a time with a restart state is complete
            cloud->writeState();
        }

        runTime.printExecutionTime(Info);
        carrierChecks::setStage("starting the next CFD step");
    }

    if (cloud.valid())
    {
        cloud->summary();
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
