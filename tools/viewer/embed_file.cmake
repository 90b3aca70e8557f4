# Writes OUTPUT, a C++ source defining `extern const char NAME[]` (the bytes of INPUT, then a NUL)
# and `extern const unsigned long NAME_size` (the byte count). Hex bytes, so no text in INPUT can end
# a literal early. Run as: cmake -DINPUT=... -DOUTPUT=... -DNAME=... -P embed_file.cmake
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" digits)
math(EXPR bytes "${digits} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," hex "${hex}")
file(WRITE "${OUTPUT}.tmp"
     "// Generated from ${INPUT} by tools/viewer/embed_file.cmake; do not edit.\n"
     "extern const char ${NAME}[];\nextern const unsigned long ${NAME}_size;\n"
     "extern const char ${NAME}[] = {${hex}0x00};\n"
     "extern const unsigned long ${NAME}_size = ${bytes}ul;\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
