// Helpers of the face-momentum corrector (pEqnFace.H).
//
// Face values of a cell field:
// linear between two cells, and on a boundary that is not coupled the value of
// the cell beside it, so that a boundary face closes the half cell of its
// cell: an inlet under a packed bed carries that half cell's drag.

namespace Foam
{

template<class Type>
tmp<GeometricField<Type, fvsPatchField, surfaceMesh>> cellFaces
(
    const GeometricField<Type, fvPatchField, volMesh>& vf
)
{
    tmp<GeometricField<Type, fvsPatchField, surfaceMesh>> tf
    (
        linearInterpolate(vf)
    );
    auto& bf = tf.ref().boundaryFieldRef();
    forAll(bf, patchi)
    {
        if (!vf.boundaryField()[patchi].coupled())
        {
            bf[patchi] = vf.boundaryField()[patchi].patchInternalField();
        }
    }
    return tf;
}

//- The cell velocity of face fluxes, the least-squares fit
//  (sum S S/|S|)^-1 sum (S/|S|) F of each cell, inverted cell by cell:
//  fvc::reconstruct's inverse of v1912 drops a direction for every cell when
//  the first cell's tensor is small in it (measured: a cell of the tube bed
//  with a z velocity of -16 000 m/s where its faces carry 2 m/s). The empty
//  directions of a 2-D mesh get a unit entry and a zero component.
inline tmp<volVectorField> fluxVelocity(const surfaceScalarField& F)
{
    const fvMesh& mesh = F.mesh();
    const volSymmTensorField T
    (
        fvc::surfaceSum(sqr(mesh.Sf())/mesh.magSf())
    );
    const volVectorField b(fvc::surfaceSum(mesh.Sf()/mesh.magSf()*F));
    tmp<volVectorField> tU
    (
        new volVectorField
        (
            IOobject("fluxVelocity", mesh.time().timeName(), mesh),
            mesh,
            dimensionedVector(F.dimensions()/dimArea, Zero)
        )
    );
    vectorField& U = tU.ref().primitiveFieldRef();
    const Vector<label>& solD = mesh.solutionD();
    forAll(U, c)
    {
        symmTensor t(T[c]);
        const scalar scale = tr(t)/3;
        if (solD.x() < 0) { t.xx() = scale; t.xy() = 0; t.xz() = 0; }
        if (solD.y() < 0) { t.yy() = scale; t.xy() = 0; t.yz() = 0; }
        if (solD.z() < 0) { t.zz() = scale; t.xz() = 0; t.yz() = 0; }
        vector u(inv(t) & b[c]);
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (solD[d] < 0)
            {
                u[d] = 0;
            }
        }
        U[c] = u;
    }
    return tU;
}

} // End namespace Foam
