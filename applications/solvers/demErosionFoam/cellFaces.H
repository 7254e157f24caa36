// Face values of a cell field for the face-momentum corrector (pEqnFace.H):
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

} // End namespace Foam
