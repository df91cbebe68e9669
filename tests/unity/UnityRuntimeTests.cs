// The Unity components' plain logic under Mono, against the real library, with the UnityEngine stub
// (bindings/unity/Tests~). Prints "N passed, N failed".
using System;
using KinematicJoints;
using KinematicJoints.Unity;
using UnityEngine;

static class UnityRuntimeTests
{
    static int passed, failed;

    static void Check(bool condition, string what)
    {
        if (condition) { ++passed; return; }
        ++failed;
        Console.Error.WriteLine("FAILED: " + what);
    }

    static void Run(string name, Action test)
    {
        try { test(); }
        catch (Exception e) { ++failed; Console.Error.WriteLine("FAILED: " + name + ": " + e); }
    }

    static int Main()
    {
        Run("a mechanism's solver defaults are the library's", DefaultsAreTheLibrarys);
        Run("a rebuild that throws leaves no disposed mechanism in place", ARebuildThatThrowsLeavesNoMechanismBehind);
        Console.WriteLine(passed + " passed, " + failed + " failed");
        return failed == 0 ? 0 : 1;
    }

    static void DefaultsAreTheLibrarys()
    {
        KinematicMechanism m = new GameObject("mechanism").AddComponent<KinematicMechanism>();
        using (Mechanism library = new Mechanism())
        {
            SolverSettings s = library.Settings;
            Check(m.damping == s.Damping, "damping " + m.damping + ", the library's " + s.Damping);
            Check(m.solverIterations == s.MaxIterations, "iterations " + m.solverIterations + ", the library's " + s.MaxIterations);
            Check(m.tolerance == s.ToleranceMm, "tolerance " + m.tolerance + ", the library's " + s.ToleranceMm);
        }
    }

    static void ARebuildThatThrowsLeavesNoMechanismBehind()
    {
        GameObject root = new GameObject("mechanism");
        KinematicMechanism m = root.AddComponent<KinematicMechanism>();
        GameObject crank = new GameObject("crank");
        crank.transform.SetParent(root.transform);
        GameObject pivotObject = new GameObject("pivot");
        pivotObject.transform.SetParent(root.transform);
        KinematicJoint pivot = pivotObject.AddComponent<KinematicJoint>();
        pivot.bodyB = crank.transform;
        m.Rebuild();
        Check(m.Built != null, "built");
        // A coupling to a joint of no mechanism of ours: the builder refuses it.
        KinematicJoint stranger = new GameObject("stranger").AddComponent<KinematicJoint>();
        GameObject couplingObject = new GameObject("coupling");
        couplingObject.transform.SetParent(root.transform);
        KinematicCoupling coupling = couplingObject.AddComponent<KinematicCoupling>();
        coupling.jointA = pivot;
        coupling.jointB = stranger;
        try
        {
            m.Rebuild();
            Check(false, "a coupling to another mechanism's joint raises");
        }
        catch (ArgumentException e) { Check(e.Message.Contains("not under mechanism"), e.Message); }
        Check(m.Built == null, "the disposed mechanism is not left in place");
    }
}
