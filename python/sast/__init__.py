# SPDX-License-Identifier: BSD-3-Clause
"""sast: Stable Arrangement Search Trees, object rearrangement planning with an embedded
physics simulator (docs/python.md).

The compiled module is sast._sast (python/module.cpp); this package re-exports it, so that
every name is sast.NAME. Type stubs: __init__.pyi (generated from the module by
python/stubgen.py at build time); py.typed marks the package as typed (PEP 561)."""
from . import _sast
from ._sast import *  # noqa: F401,F403

__version__: str = _sast.__version__
__all__ = [name for name in dir(_sast) if not name.startswith("_")]

# The classes and functions say they are sast's (repr, help(), pickling by name), not the
# private module's.
for _name in __all__:
    _value = getattr(_sast, _name)
    try:
        _value.__module__ = __name__
    except (AttributeError, TypeError):
        pass
del _name, _value
