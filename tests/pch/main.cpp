// The source of the visnav_test_pch_<n> targets (cmake/VisNavTestPch.cmake): they exist to
// build the precompiled header the tests share; the executable itself is never run.
int main() { return 0; }
