// The C# side of bench/managed/run.sh: delta19 along the trajectory of trajectory.h through the
// binding, as native_steps.c does through kj.h, and the garbage a Unity frame makes: 1000 frames of
// SceneSolver.SolveAll over 100 mechanisms built from component data, each frame setting a drive and
// reading every pose, counted by Mono's allocation counter.
// Prints "csharp CASE median_us p99_us" lines and "csharp garbage BYTES COLLECTIONS".
// Usage: mono ManagedBench.exe DELTA19_JSON [--garbage-only]
using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using KinematicJoints;
using KinematicJoints.Unity;

static class ManagedBench
{
    const int Drives = 4, Warmup = 200, Steps = 2000, Batch = 100, BatchWarmup = 10, BatchSteps = 200;

    // trajectory.h's kjm_drive_offset.
    static double DriveOffset(int drive, int step, int phase)
    {
        const double turn = 6.283185307179586;
        if (drive == 3) return 90.0 * Math.Sin(turn * step / 400.0 + 0.1 * phase);
        return 20.0 * Math.Sin(turn * step / 200.0 + turn * drive / 3.0 + 0.1 * phase);
    }

    sealed class Delta
    {
        public Mechanism Mechanism;
        public int[] Joints;
        public double[] Start = new double[Drives], Values = new double[Drives];
        public Pose[] Poses;

        public Delta(string json)
        {
            Mechanism = Mechanism.FromJson(json);
            Joints = Mechanism.ActiveJoints();
            if (Joints.Length != Drives) throw new Exception("delta19 has " + Joints.Length + " drives");
            for (int i = 0; i < Drives; ++i) Start[i] = Mechanism.GetValue(new JointId(Joints[i]));
            Poses = new Pose[Mechanism.BodyCount];
        }

        public void SetDrives(int step, int phase)
        {
            for (int i = 0; i < Drives; ++i) Values[i] = Start[i] + DriveOffset(i, step, phase);
            Mechanism.SetDriveValues(Joints, Values);
        }
    }

    static readonly double TicksToUs = 1e6 / Stopwatch.Frequency;

    static void Report(string name, double[] samples)
    {
        Array.Sort(samples);
        Console.WriteLine("csharp {0} {1:F3} {2:F3}", name, samples[samples.Length / 2], samples[(int)(0.99 * (samples.Length - 1))]);
    }

    static void Timings(string json)
    {
        var one = new Delta(json);
        var samples = new double[Steps];
        for (int k = 0; k < Warmup + Steps; ++k)
        {
            long t0 = Stopwatch.GetTimestamp();
            one.SetDrives(k, 0);
            SolveReport report = one.Mechanism.Solve();
            long t1 = Stopwatch.GetTimestamp();
            if (!report.IsConverged) throw new Exception("delta19 did not converge at step " + k);
            if (k >= Warmup) samples[k - Warmup] = (t1 - t0) * TicksToUs;
        }
        Report("delta19_step", samples);

        var many = new List<Delta>();
        var mechanisms = new List<Mechanism>();
        for (int m = 0; m < Batch; ++m)
        {
            many.Add(new Delta(json));
            mechanisms.Add(many[m].Mechanism);
        }
        var ids = new ulong[Batch];
        var reports = new SolveReport[Batch];
        var batchSamples = new double[BatchSteps];
        for (int threads = 1; threads <= 2; ++threads)
        {
            for (int k = 0; k < BatchWarmup + BatchSteps; ++k)
            {
                long t0 = Stopwatch.GetTimestamp();
                for (int m = 0; m < Batch; ++m) many[m].SetDrives(k, m);
                Mechanism.SolveBatch(mechanisms, ids, threads, reports);
                for (int m = 0; m < Batch; ++m) many[m].Mechanism.GetBodyPoses(many[m].Poses);
                long t1 = Stopwatch.GetTimestamp();
                if (k >= BatchWarmup) batchSamples[k - BatchWarmup] = (t1 - t0) * TicksToUs;
            }
            Report(threads == 1 ? "batch100_1_thread" : "batch100_2_threads", batchSamples);
        }
    }

    // The fourbar of the Mono tests (crank 60, coupler 180, rocker 120, ground 200 mm) in Unity's x-y
    // plane at a crank angle of 60 degrees, as a scene's components describe it.
    static BuiltMechanism BuildFourbar()
    {
        double ax = 60 * Math.Cos(Math.PI / 3), ay = 60 * Math.Sin(Math.PI / 3);
        double ex = 200 - ax, ey = -ay, dist = Math.Sqrt(ex * ex + ey * ey);
        double along = (180 * 180 - 120 * 120 + dist * dist) / (2 * dist), across = Math.Sqrt(180 * 180 - along * along);
        double bx = ax + (ex * along - ey * across) / dist, by = ay + (ey * along + ex * across) / dist;
        var axis = new UnityVector(0, 0, 1);
        var bodies = new List<BodyData>
        {
            new BodyData { Name = "frame", IsFixed = true }, new BodyData { Name = "crank" },
            new BodyData { Name = "coupler", Position = new UnityVector(ax / 1000, ay / 1000, 0) },
            new BodyData { Name = "rocker", Position = new UnityVector(0.2, 0, 0) },
        };
        var joints = new List<JointData>
        {
            new JointData { Name = "motor", BodyA = "frame", BodyB = "crank", AxisA = axis, Driven = true, DriveValue = 0 },
            new JointData { Name = "crank_coupler", BodyA = "crank", BodyB = "coupler", AnchorA = new UnityVector(ax, ay, 0), AxisA = axis },
            new JointData { Name = "coupler_rocker", BodyA = "coupler", BodyB = "rocker", AnchorA = new UnityVector(bx - ax, by - ay, 0),
                            AnchorB = new UnityVector(bx - 200, by, 0), AxisA = axis },
            new JointData { Name = "rocker_ground", BodyA = "frame", BodyB = "rocker", AnchorA = new UnityVector(200, 0, 0), AxisA = axis },
        };
        return MechanismBuilder.Build(bodies, joints);
    }

    static void Garbage()
    {
        const int Frames = 1000;
        var built = new List<BuiltMechanism>();
        for (int m = 0; m < Batch; ++m) built.Add(BuildFourbar());
        var reports = new SolveReport[Batch];
        var positions = new UnityVector[4];
        var rotations = new UnityRotation[4];
        Action<int> frame = f =>
        {
            for (int m = 0; m < Batch; ++m) built[m].SetDrive("motor", 0.5 * f + m);
            SceneSolver.SolveAll(built, reports);
            for (int m = 0; m < Batch; ++m) built[m].ReadPoses(positions, rotations);
        };
        for (int f = 0; f < 10; ++f) frame(f);  // the first frames size the solver's scratch
        // The counter counts on this runtime: a known allocation reads as at least its size.
        long probeStart = GC.GetAllocatedBytesForCurrentThread();
        var probe = new double[1000];
        long probed = GC.GetAllocatedBytesForCurrentThread() - probeStart;
        GC.KeepAlive(probe);
        if (probed < 8000) throw new Exception("Mono's allocation counter saw " + probed + " bytes of an 8000-byte array");
        int collections = GC.CollectionCount(0);
        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int f = 10; f < 10 + Frames; ++f) frame(f);
        long garbage = GC.GetAllocatedBytesForCurrentThread() - before;
        for (int m = 0; m < Batch; ++m)
        {
            if (!reports[m].IsConverged) throw new Exception("fourbar " + m + " did not converge");
        }
        Console.WriteLine("csharp garbage {0} {1}", garbage, GC.CollectionCount(0) - collections);
        foreach (BuiltMechanism b in built) b.Dispose();
    }

    static int Main(string[] args)
    {
        if (args.Length < 1)
        {
            Console.Error.WriteLine("usage: mono ManagedBench.exe DELTA19_JSON [--garbage-only]");
            return 2;
        }
        if (args.Length < 2 || args[1] != "--garbage-only") Timings(File.ReadAllText(args[0]));
        Garbage();
        return 0;
    }
}
