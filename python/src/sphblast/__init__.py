"""sphblast: run the SphBlast FMU (Godunov SPH blast waves, FMI 2.0 co-simulation) from Python.

simulate(...)  one run -> DataFrame of the outputs at the communication points (+ attrs["final"])
sweep(grid)    many runs on dask -> one row per case, optionally a Parquet file, resumable
pi_diagram(z, mu, structure)  P-I iso-damage curves of the Sdof FMU under SphBlast wall loads
"""

from .fmu import FmuError, FmuWarning, Model, ParameterError, find_fmu, model, simulate
from .pi import (WallLoad, charge_for_ductility, impulsive_asymptote, pi_diagram, plot_pi,
                 quasi_static_asymptote, sdof_ductility, wall_load)
from .sweeps import FmuTask, Task, expand, failed, sweep, SweepAborted

__all__ = ["simulate", "sweep", "expand", "failed", "find_fmu", "model", "Model", "FmuTask", "Task",
           "ParameterError", "FmuError", "FmuWarning", "SweepAborted", "pi_diagram", "plot_pi", "wall_load", "WallLoad",
           "charge_for_ductility", "sdof_ductility", "impulsive_asymptote", "quasi_static_asymptote"]
__version__ = "0.1.0"
