// workshop_program.cpp itself, as the same user compiles it when the program links the compiled
// library CGAL::Developable_approximation_library (a separate file only so that compile_cost.py
// finds its own compile command).
#include "workshop_program.cpp"
