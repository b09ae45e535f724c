"""Linear analysis of the closed loop: linearization from directional derivatives, trim,
loop margins, and the check of the linear loops against the nonlinear FMUs."""
