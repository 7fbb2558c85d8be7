// engine_abi.hpp -- the calling convention between rsrkit.core.solve.native (Python) and
// its compiled module _fk_engine (fk_module.cpp): what EngineSpec holds, what Engine's
// methods take and return. Bump the number whenever either side changes; it is written
// only here: the module is compiled with it and the Python side reads it from this file
// (rsrkit._native.header_abi), so that a module built before a bump is refused with a
// one-line "reinstall rsrkit" status and the Python path runs.
#pragma once

#define RSRKIT_FK_ENGINE_ABI 16
