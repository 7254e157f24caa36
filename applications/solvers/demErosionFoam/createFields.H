#include "readGravitationalAcceleration.H"

IOdictionary transportProperties
(
    IOobject
    (
        "transportProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ_IF_MODIFIED,
        IOobject::NO_WRITE
    )
);

//- Name of the carrier phase: the void fraction is alpha.<continuousPhase>
const word continuousPhase
(
    transportProperties.getOrDefault<word>("continuousPhase", "air")
);

// A floating-point exception names the stage of the run and the state of U
// and p; a value of p or U that is not a finite number stops the run naming
// the file, the cell and what to change (carrierChecks.H)
carrierChecks::watch(nullptr, nullptr);

Info<< "Reading field p\n" << endl;
autoPtr<volScalarField> pPtr
(
    carrierChecks::read<volScalarField>
    (
        IOobject
        (
            "p",
            runTime.timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        mesh
    )
);
volScalarField& p = pPtr.ref();

Info<< "Reading field U\n" << endl;
autoPtr<volVectorField> UPtr
(
    carrierChecks::read<volVectorField>
    (
        IOobject
        (
            "U",
            runTime.timeName(),
            mesh,
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        mesh
    )
);
volVectorField& U = UPtr.ref();
carrierChecks::watch(&U, &p);
carrierChecks::setStage("setting up the run");

#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

singlePhaseTransportModel carrierTransport(U, phi);

Info<< "Reading/creating void fraction "
    << IOobject::groupName("alpha", continuousPhase) << nl << endl;
volScalarField alphac
(
    IOobject
    (
        IOobject::groupName("alpha", continuousPhase),
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedScalar("one", dimless, 1.0),
    zeroGradientFvPatchScalarField::typeName
);
alphac.correctBoundaryConditions();

surfaceScalarField alphacf("alphacf", fvc::interpolate(alphac));

// Phase-weighted flux; ungrouped, so that the carrier's turbulence model reads
// constant/turbulenceProperties and names its fields k, epsilon, nut, ...
surfaceScalarField alphaPhic("alphaPhi", alphacf*phi);

// The superficial flux of the step before (the face-momentum corrector's
// inertia, pEqnFace.H)
surfaceScalarField alphaPhic0("alphaPhi0", alphaPhic);

Info<< "Creating turbulence model\n" << endl;
autoPtr<PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>>
turbulence
(
    PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>::New
    (
        alphac,
        U,
        alphaPhic,
        phi,
        carrierTransport
    )
);

// The particle cloud, when the case has constant/demProperties
const dimensionedScalar rhoc("rho", dimDensity, transportProperties);

autoPtr<demCloud> cloud;
if
(
    IOobject
    (
        "demProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ
    ).typeHeaderOk<IOdictionary>(true)
)
{
    Info<< "Creating the DEM particle cloud (constant/demProperties)\n" << endl;
    cloud.reset
    (
        new demCloud
        (
            U, p, alphac, g, rhoc.value(),
            rhoc.value()*gAverage(carrierTransport.nu()().primitiveField())
        )
    );
    alphacf = fvc::interpolate(alphac);
    alphaPhic = alphacf*phi;
}
else
{
    Info<< "No constant/demProperties: carrier gas only\n" << endl;
}

// Coupling formulation (constant/demProperties coupling/formulation,
// doc/physics.md 4.1): model A weights the pressure gradient and gravity of the
// gas with the void fraction, model B does not
const bool couplingModelB
(
    cloud.valid()
 && cloud->formulation() == demCloud::couplingFormulation::B
);

// Keep the old time level of the void fraction from the start, with the
// particles of the start time in it: the particles change alphac at the
// beginning of every step, before d(alphac)/dt is first asked for
alphac.oldTime();

// coupling/solveCarrier off (one-way): the gas fields of the start time are
// kept, the carrier is not solved (doc/demProperties.md)
const bool solveCarrier(!cloud.valid() || cloud->solveCarrier());
if (!solveCarrier)
{
    Info<< "Carrier frozen (coupling/solveCarrier off): U, p and the "
        << "turbulence of time " << runTime.timeName() << " are kept\n"
        << endl;
}

// PIMPLE/faceMomentum (system/fvSolution): the pressure corrector in face
// momentum, for beds whose void fraction jumps from cell to cell (pEqnFace.H;
// doc/physics.md 4.4). It takes the Euler time derivative.
const bool faceMomentum
(
    pimple.dict().lookupOrDefault<Switch>("faceMomentum", false)
);
if (faceMomentum)
{
    const word ddtName("ddt(" + alphac.name() + ',' + U.name() + ')');
    const word scheme(mesh.ddtScheme(ddtName));
    if (scheme != "Euler")
    {
        FatalIOErrorInFunction(mesh.ddtScheme(ddtName))
            << "PIMPLE/faceMomentum yes (system/fvSolution) needs the Euler "
            << "time derivative for " << ddtName << " in system/fvSchemes, "
            << "not " << scheme << ": set ddtSchemes/default Euler or "
            << "faceMomentum no" << exit(FatalIOError);
    }
    Info<< "Pressure corrector in face momentum (PIMPLE/faceMomentum yes)\n"
        << endl;
}
