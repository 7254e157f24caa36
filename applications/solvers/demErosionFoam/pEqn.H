// Pressure correction of the phase-weighted carrier (model A): the pressure
// gradient acts as alpha grad(p), so continuity, d(alpha)/dt + div(alphaf phi) = 0,
// gives a Laplacian with the coefficient alphaf^2 rAUf.
{
    volScalarField rAU(1.0/UEqn.A());
    surfaceScalarField rAUf("Dp", fvc::interpolate(rAU));
    surfaceScalarField alphacRAUf("alphacRAUf", alphacf*rAUf);

    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA)
      + alphacRAUf*fvc::ddtCorr(U, phi)
    );

    if (p.needReference())
    {
        adjustPhi(phiHbyA, U, p);
    }

    // Gravity as a face flux, after the flux balance of a closed domain
    // (its wall fluxes are balanced by the pressure, not by adjustPhi)
    phiHbyA += alphacRAUf*(g & mesh.Sf());

    // Update the pressure BCs to ensure flux consistency
    constrainPressure(p, U, phiHbyA, alphacRAUf);

    // Non-orthogonal pressure corrector loop
    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(alphacf*alphacRAUf, p)
         ==
            fvc::ddt(alphac) + fvc::div(alphacf*phiHbyA)
        );

        pEqn.setReference(pRefCell, pRefValue);

        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux()/alphacf;
        }
    }

    p.relax();

    U = HbyA + rAU*alphac*(g - fvc::grad(p));
    U.correctBoundaryConditions();

    alphaPhic = alphacf*phi;
}

#include "continuityErrs.H"
