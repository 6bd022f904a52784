# detect tests (tests/detect/<stage>_test.cpp)
