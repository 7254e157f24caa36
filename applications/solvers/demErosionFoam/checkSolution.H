// Stop with a clear message when the carrier solution is no longer finite,
// before anything non-finite is written: the field, the cell or boundary
// face, and what to change (carrierChecks.H). Times already written stay as
// they are.
carrierChecks::finite
(
    U, carrierChecks::stage::solved, "at the end of the CFD step"
);
carrierChecks::finite
(
    p, carrierChecks::stage::solved, "at the end of the CFD step"
);
