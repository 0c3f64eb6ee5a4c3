# cmake -DINPUT=x.spv -DOUTPUT=x.inl -DNAME=k_x -P PrismEmbedSpirv.cmake
# Writes the SPIR-V binary as a uint32_t array (SPIR-V is little-endian words).
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" length)
math(EXPR remainder "${length} % 8")
if(length EQUAL 0 OR NOT remainder EQUAL 0)
  message(FATAL_ERROR "${INPUT}: not a SPIR-V binary (${length} hex digits)")
endif()
# Each 8 hex digits are one little-endian word: reorder bytes to 0xDDCCBBAA.
string(REGEX REPLACE "(..)(..)(..)(..)" "0x\\4\\3\\2\\1u," words "${hex}")
file(WRITE "${OUTPUT}.tmp" "// Generated from ${INPUT}\nconstexpr uint32_t ${NAME}[] = {${words}};\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
