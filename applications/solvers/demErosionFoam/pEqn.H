// Pressure correction of the phase-weighted carrier. Continuity,
// d(alpha)/dt + div(alphaf phi) = 0, with the face flux
//   phi = phiHbyA + rAUp_f (g & Sf) - rAUp_f snGrad(p) |Sf|
// gives a Laplacian with the coefficient alphaf rAUp_f, where rAUp_f is the
// coefficient of the pressure gradient in the flux: alphaf rAUf for coupling
// model A (the gas feels alpha grad(p)), rAUf for model B (grad(p)). Gravity
// carries the same coefficient, so that a hydrostatic pressure balances it
// exactly on every face in both models.
{
    volScalarField rAU(1.0/UEqn.A());
    surfaceScalarField rAUf("Dp", fvc::interpolate(rAU));
    surfaceScalarField alphacRAUf("alphacRAUf", alphacf*rAUf);
    const surfaceScalarField& rAUpf = couplingModelB ? rAUf : alphacRAUf;

    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    // The time-derivative correction follows d(alpha U)/dt in both models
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
    phiHbyA += rAUpf*(g & mesh.Sf());

    // Update the pressure BCs to ensure flux consistency
    constrainPressure(p, U, phiHbyA, rAUpf);

    // Non-orthogonal pressure corrector loop
    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(alphacf*rAUpf, p)
         ==
            fvc::ddt(alphac) + fvc::div(alphacf*phiHbyA)
        );

        pEqn.setReference(pRefCell, pRefValue);
        carrierChecks::finiteBoundary
        (
            p, "on its boundary (before the pressure solve)"
        );

        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux()/alphacf;
        }
    }

    p.relax();

    if (couplingModelB)
    {
        U = HbyA + rAU*(g - fvc::grad(p));
    }
    else
    {
        U = HbyA + rAU*alphac*(g - fvc::grad(p));
    }
    U.correctBoundaryConditions();

    alphaPhic = alphacf*phi;
}

#include "continuityErrs.H"
