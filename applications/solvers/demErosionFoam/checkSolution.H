// Stop with a clear message when the carrier solution is no longer finite,
// before anything non-finite is written. Times already written stay as they are.
{
    const scalar magUMax = gMax(mag(U)().primitiveField());
    const scalar magPMax = gMax(mag(p)().primitiveField());

    if (!std::isfinite(magUMax) || !std::isfinite(magPMax))
    {
        FatalErrorInFunction
            << "The carrier flow diverged at time " << runTime.timeName()
            << " (max |U| = " << magUMax << ", max |p| = " << magPMax << ")."
            << nl << "    Nothing was written for this time; the times"
            << " written before are intact." << nl
            << "    Reduce deltaT or maxCo in system/controlDict, or check"
            << " the boundary conditions and system/fvSchemes."
            << exit(FatalError);
    }
}
