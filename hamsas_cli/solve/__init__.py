"""Floor 4: solving a model -- the kernel (dynamic stiffness, eigenproblem, batched direct
solve), modes, transmissibility (modal and direct), stacked solves, state space, features."""

from hamsas_cli.solve.kernel import angular_frequency, dynamic_stiffness
from hamsas_cli.solve.modes import Mode, modes
from hamsas_cli.solve.transmissibility import SOLVERS, Transmissibility, log_grid, transmissibility

__all__ = ["SOLVERS", "Mode", "Transmissibility", "angular_frequency", "dynamic_stiffness",
           "log_grid", "modes", "transmissibility"]
