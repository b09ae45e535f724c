"""What a run is reported as: metrics, figures, the top view and its animation, and the FMU
interface docs."""
