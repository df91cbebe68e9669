// The Mono test programs' tally: each check passes or fails, a test that throws fails, and the
// program prints "N passed, N failed" and exits 1 on any failure.
using System;

static class Checks
{
    static int passed, failed;

    public static void Check(bool condition, string what)
    {
        if (condition) { ++passed; return; }
        ++failed;
        Console.Error.WriteLine("FAILED: " + what);
    }

    public static void Run(string name, Action test)
    {
        try { test(); }
        catch (Exception e) { ++failed; Console.Error.WriteLine("FAILED: " + name + ": " + e); }
    }

    public static int Report()
    {
        Console.WriteLine(passed + " passed, " + failed + " failed");
        return failed == 0 ? 0 : 1;
    }
}
