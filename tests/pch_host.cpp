// The host of the tests' precompiled headers (tests/CMakeLists.txt, BS_PCH): compiles them once per
// layer for every test of that layer to reuse.
int main()
{
    return 0;
}
