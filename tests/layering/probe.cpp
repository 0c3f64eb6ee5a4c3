// Compiled only by the layering tests: one #include, seen with one layer's include roots.
#include PRISM_PROBE_HEADER
