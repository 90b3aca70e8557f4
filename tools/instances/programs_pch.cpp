// The object of the programs' precompiled header (programs_pch.hpp), shared by their targets (REUSE_FROM).
