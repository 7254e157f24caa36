// demErosionFoam -advise: the regime of the case and the models it needs
// (regimeAdvisor, doc/advisor.md), from the dictionaries, the mesh and U
{
    IOdictionary transport
    (
        IOobject
        (
            "transportProperties", runTime.constant(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    );
    const dimensionedScalar rho("rho", dimDensity, transport);
    const dimensionedScalar nu("nu", dimViscosity, transport);
    const volVectorField U
    (
        IOobject
        (
            "U", runTime.timeName(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE
        ),
        mesh
    );
    const demSettings settings(mesh);
    regimeAdvisor::advise(mesh, settings, U, rho.value(), nu.value());
}
