"""Results in other tools' formats: MoveIt's ompl_planning.yaml, OMPL's benchmark log."""
