"""sphblast: run the SphBlast FMU (Godunov SPH blast waves, FMI 2.0 co-simulation) from Python.

simulate(...)  one run -> DataFrame of the outputs at the communication points (+ attrs["final"])
sweep(grid)    many runs on dask -> one row per case, optionally a Parquet file, resumable
"""

from .fmu import FmuError, Model, ParameterError, find_fmu, model, simulate
from .sweeps import FmuTask, Task, expand, failed, sweep

__all__ = ["simulate", "sweep", "expand", "failed", "find_fmu", "model", "Model", "FmuTask", "Task",
           "ParameterError", "FmuError"]
__version__ = "0.1.0"
