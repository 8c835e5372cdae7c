"""Control bases u(t) = P(t) lambda: the abstract :class:`ControlBasis` and its three members.

``BASES`` maps the task-file name (``control.basis``) to the class.
"""

from .basis import ControlBasis
from .bspline import BSplineBasis
from .fourier import FourierBasis
from .legendre import LegendreBasis

BASES = {cls.name: cls for cls in (FourierBasis, LegendreBasis, BSplineBasis)}

__all__ = ["BASES", "BSplineBasis", "ControlBasis", "FourierBasis", "LegendreBasis"]
