// Pressure correction in face momentum (PIMPLE/faceMomentum yes), for beds
// whose void fraction and drag jump from cell to cell (doc/physics.md 4.4).
//
// The momentum balance is solved for the superficial face flux F = alphaf phi.
// A cell's balance, per superficial velocity U_s = alpha U, is
//   (A/(c alpha)) U_s = H'/c + U_s0/(c dt) + g - grad(p),
// c = alpha (model A) or 1 (model B), A the diagonal of UEqn (inertia, drag,
// convection), H' its off-diagonal part and explicit sources, U_s0 the flux of
// the step before. On a face between cells P and N the coefficients are the
// means of the two half cells, so that the pressure drop from P to N is that
// of their drag in series:
//   F = Df (interp(H'/c) & Sf + interp(1/c) F0/dt + (g & Sf) - snGrad(p) |Sf|),
//   Df = 1/interp(A/(c alpha)),
// and the inertia of a steady flux cancels for any dt. Boundary faces that
// are not coupled take their cell's coefficients (cellFaces.H): the inlet's
// fixedFluxPressure then carries the drag of the half cell above it. The cell
// velocity is rebuilt from the superficial face fluxes, U = reconstruct(F)/alpha,
// so that the drag on the particles follows the flux that continuity keeps
// (fluxVelocity, cellFaces.H: the least-squares fit of the fluxes).
{
    const dimensionedScalar dt(runTime.deltaT());

    volScalarField rc("rc", 1.0/alphac);
    if (couplingModelB)
    {
        rc == dimensionedScalar("one", dimless, 1.0);
    }

    const volScalarField A(UEqn.A());
    const volVectorField Hp
    (
        "Hp",
        UEqn.H() - alphac.oldTime()*U.oldTime()/dt
    );

    const surfaceScalarField Df
    (
        "Df",
        1.0/cellFaces(volScalarField("Ac", A*rc/alphac))
    );

    surfaceScalarField FHbyA
    (
        "FHbyA",
        Df
       *(
            (cellFaces(volVectorField("Hc", Hp*rc)) & mesh.Sf())
          + cellFaces(rc)*alphaPhic0/dt
        )
    );

    if (p.needReference())
    {
        adjustPhi(FHbyA, U, p);
    }

    FHbyA += Df*(g & mesh.Sf());

    // fixedFluxPressure: the snGrad that gives the boundary's superficial
    // flux alphaf (U & Sf)
    constrainPressure
    (
        p, U, surfaceScalarField(FHbyA/alphacf), surfaceScalarField(Df/alphacf)
    );

    surfaceScalarField F("F", FHbyA);
    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(Df, p)
         ==
            fvc::ddt(alphac) + fvc::div(FHbyA)
        );

        pEqn.setReference(pRefCell, pRefValue);
        carrierChecks::finiteBoundary
        (
            p, "on its boundary (before the pressure solve)"
        );

        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            F = FHbyA - pEqn.flux();
        }
    }

    p.relax();

    alphaPhic = F;
    phi = F/alphacf;
    U.primitiveFieldRef() =
        fluxVelocity(F)().primitiveField()/alphac.primitiveField();
    U.correctBoundaryConditions();
}

#include "continuityErrs.H"
