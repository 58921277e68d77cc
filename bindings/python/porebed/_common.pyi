# Type stubs of porebed._common (private helpers; the public names are re-exported by porebed).
import os
from typing import Any, Callable, Mapping, Optional, TypeVar, Union

_Self = TypeVar("_Self", bound="OwnedHandle")

#: A file name: str, bytes or os.PathLike.
_PathLike = Union[str, bytes, "os.PathLike[str]", "os.PathLike[bytes]"]
#: progress(fraction in [0, 1], stage) -> a true value cancels the run.
_Progress = Optional[Callable[[float, str], Any]]
#: Options of a run: option key -> a real number.
_Options = Optional[Mapping[str, float]]

class Error(Exception):
    status: int
    status_name: str
    message: str
    report: Any
    def __init__(self, status: int, message: Optional[str] = ..., report: Any = ...) -> None: ...

class OwnedHandle:
    def __init__(self, *args: Any, **kwargs: Any) -> None: ...
    def close(self) -> None: ...
    @property
    def closed(self) -> bool: ...
    def __enter__(self: _Self) -> _Self: ...
    def __exit__(self, *exc_info: Any) -> None: ...
