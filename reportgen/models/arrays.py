"""Type aliases of the physics core (SI floats, numpy arrays); no runtime behaviour."""

from __future__ import annotations

from typing import Any, TypeAlias

import numpy as np
from numpy.typing import NDArray

__all__ = ["FloatArray", "ComplexArray", "FloatOrArray"]

#: An array of SI floats.
FloatArray: TypeAlias = NDArray[np.float64]
#: An array of complex SI values (receptances, impedances, transfer functions).
ComplexArray: TypeAlias = NDArray[np.complex128]
#: A float or an array of floats, for arguments used in arithmetic as given (numpy broadcasting; any numeric dtype).
FloatOrArray: TypeAlias = float | NDArray[Any]
