# Type stub of porebed.capi, the SWIG-generated low-level module (one function per C symbol of
# porebed.h, returning status codes). Its generated capi.py does not type-check, so the stub
# leaves every name untyped; the typed API is the porebed package itself.
from typing import Any

def __getattr__(name: str) -> Any: ...
