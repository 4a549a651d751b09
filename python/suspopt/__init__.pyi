# Type stubs of the suspopt package (docs/python.md).
from typing import Any, Dict, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

Range = Tuple[float, float, float]

class InputError(ValueError): ...
class OutputError(OSError): ...
class SweepError(RuntimeError): ...

class Mechanism:
    @staticmethod
    def from_yaml(text: str, source: str = "<string>") -> Mechanism: ...
    @property
    def name(self) -> str: ...
    @property
    def joints(self) -> Dict[str, npt.NDArray[np.float64]]: ...
    @property
    def travel(self) -> Range: ...
    @property
    def has_steering(self) -> bool: ...
    def to_yaml(self) -> str: ...
    def analyze(
        self,
        travel: Optional[Range] = None,
        rack: Union[None, bool, Range] = None,
        *,
        tolerance_mm: float = 1e-10,
        predictor: str = "cubic",
        allow_incomplete: bool = False,
        as_frame: Optional[bool] = None,
    ) -> Union[Dict[str, npt.NDArray[np.float64]], Any]: ...

def load(path: str) -> Mechanism: ...
