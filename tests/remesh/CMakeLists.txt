# remesh tests (tests/remesh/<stage>_test.cpp)
