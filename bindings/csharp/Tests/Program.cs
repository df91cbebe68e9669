// Mono tests of the C# binding against the real shared library. Prints "N passed, N failed".
// Usage: mono KinematicJointsTests.exe ABI_LAYOUT_FILE
using System;
using static Checks;
using System.Collections.Generic;
using System.IO;
using System.Runtime.InteropServices;
using KinematicJoints;
using KinematicJoints.Unity;

static class Program
{

    static double Wrap(double deg) { return Math.IEEERemainder(deg, 360.0); }

    static int Main(string[] args)
    {
        Run("struct layouts agree with the C compiler", () => LayoutAgrees(args.Length > 0 ? args[0] : null));
        Run("fourbar follows Freudenstein", FourbarFollowsFreudenstein);
        Run("delta19 follows its closed-form forward kinematics", Delta19FollowsClosedForm);
        Run("delta19 inverse round trip", Delta19InverseRoundTrip);
        Run("bad calls raise with the library's message", BadCallsRaise);
        Run("disposal and finalizers release mechanisms", DisposalIsSafe);
        Run("every output struct arrives whole", OutputsArriveWhole);
        Run("Unity frames convert consistently", UnityFramesAreConsistent);
        Run("joint types and their units come from the library's table", JointTypesComeFromTheLibrary);
        Run("a fourbar built from Unity component data follows Freudenstein", UnityBuiltFourbar);
        Run("a rack and pinion and a screw built from Unity component data move by their ratio and lead", UnityBuiltRackAndScrew);
        Run("a telescope's slide and a table's x driven per coordinate from Unity component data", UnityBuiltCoordinates);
        Run("a batch is bit-identical to solving each alone", BatchMatchesSolvingAlone);
        Run("a pinned slider misses its drive in millimetres, a pinned crank in degrees", ResidualsByUnit);
        Run("JSON round trip solves bit-identically; bad files raise with the position", JsonRoundTrip);
        Run("assembly closes a slider-crank thrown far off onto its closed form", AssemblyClosesSliderCrank);
        Run("the slider-crank's velocities follow the closed form; a wrong rate count raises", SliderCrankVelocities);
        Run("a restored delta19 continues as its twin, its joints read back closed and drawn at their anchors; a damaged snapshot raises", Delta19SnapshotRoundTrip);
        Run("gizmo lines: the library's drawing in Unity's frame and metres, open joints dashed, the selected joint's sides coloured", GizmoLinesMapTheDrawing);
        return Report();
    }


    // ---- layout: every size and offset from tests/c/print_layout.c
    static readonly Dictionary<string, Type> Structs = new Dictionary<string, Type>
    {
        { "kj_vec3", typeof(Vec3) }, { "kj_quat", typeof(Quat) }, { "kj_pose", typeof(Pose) }, { "kj_body_def", typeof(BodyDef) },
        { "kj_joint_def", typeof(JointDef) }, { "kj_coupling_def", typeof(CouplingDef) }, { "kj_solver_settings", typeof(SolverSettings) }, { "kj_solve_report", typeof(SolveReport) },
        { "kj_assembly_report", typeof(AssemblyReport) }, { "kj_assembly_settings", typeof(AssemblySettings) },
        { "kj_joint_type_info", typeof(JointTypeInfo) }, { "kj_joint_state", typeof(JointState) }, { "kj_coordinate_state", typeof(CoordinateState) }, { "kj_validation_report", typeof(ValidationReport) }, { "kj_message", typeof(NativeMessage) },
        { "kj_twist", typeof(Twist) }, { "kj_velocity_report", typeof(VelocityReport) }, { "kj_singularity_report", typeof(SingularityReport) }, { "kj_joint_readout", typeof(JointReadout) },
        { "kj_draw_segment", typeof(DrawSegment) }, { "kj_draw_point", typeof(DrawPoint) }, { "kj_draw_label", typeof(DrawLabel) },
    };

    // kj_joint_readout's arrays are numbered fields in C# (blittable): each is found by its first.
    static readonly HashSet<string> ReadoutArrays = new HashSet<string> { "scalar_flags", "scalar_value", "lower_limit", "upper_limit", "to_lower", "to_upper" };

    static string PascalCase(string type, string field)
    {
        if (type == "kj_joint_readout" && ReadoutArrays.Contains(field)) return PascalCase(field) + "0";
        return PascalCase(field);
    }

    static string PascalCase(string field)
    {
        if (field == "text") return "Text0";
        if (field == "coordinates") return "Coordinate0";
        if (field == "coordinate_names") return "CoordinateName0";
        if (field == "coordinate_units") return "CoordinateUnit0";
        string[] parts = field.Split('_');
        string result = "";
        foreach (string p in parts) result += p.Length == 0 ? "" : char.ToUpperInvariant(p[0]) + p.Substring(1);
        return result.Replace("Mm", "Mm");
    }

    static void LayoutAgrees(string file)
    {
        Check(file != null && File.Exists(file), "layout file given: " + file);
        if (file == null || !File.Exists(file)) return;
        int checkedCount = 0;
        foreach (string line in File.ReadAllLines(file))
        {
            string[] words = line.Split(' ');
            string[] key = words[0].Split('.');
            Type type = Structs[key[0]];
            int expected = int.Parse(words[2]);
            int actual = words[1] == "size" ? Marshal.SizeOf(type) : (int)Marshal.OffsetOf(type, PascalCase(key[0], key[1]));
            Check(actual == expected, words[0] + ": C# " + actual + ", C " + expected);
            ++checkedCount;
        }
        Check(checkedCount >= 80, "layout lines checked: " + checkedCount);
    }

    // ---- fourbar through the binding
    static double Freudenstein(double crankDeg, double sign)
    {
        double a = 60, b = 180, c = 120, d = 200, t2 = crankDeg * Math.PI / 180;
        double k1 = d / a, k2 = d / c, k3 = (a * a - b * b + c * c + d * d) / (2 * a * c);
        double A = Math.Cos(t2) - k1 - k2 * Math.Cos(t2) + k3, B = -2 * Math.Sin(t2), C = k1 - (k2 + 1) * Math.Cos(t2) + k3;
        return 2 * Math.Atan2(-B + sign * Math.Sqrt(B * B - 4 * A * C), 2 * A) * 180 / Math.PI;
    }

    // The coupler-rocker pin on the upper branch: |B - A| = 180, |B - O4| = 120, crank at 60 deg.
    static Vec3 UpperPin(out Vec3 crankTip)
    {
        double ax = 60 * Math.Cos(Math.PI / 3), ay = 60 * Math.Sin(Math.PI / 3);
        double ex = 200 - ax, ey = -ay, dist = Math.Sqrt(ex * ex + ey * ey);
        double along = (180 * 180 - 120 * 120 + dist * dist) / (2 * dist), across = Math.Sqrt(180 * 180 - along * along);
        crankTip = new Vec3(ax, ay, 0);
        return new Vec3(ax + (ex * along - ey * across) / dist, ay + (ey * along + ex * across) / dist, 0);
    }

    static Vec3 Sub(Vec3 a, Vec3 b) { return new Vec3(a.X - b.X, a.Y - b.Y, a.Z - b.Z); }

    static void FourbarFollowsFreudenstein()
    {
        Vec3 A;
        Vec3 B = UpperPin(out A);
        Vec3 O4 = new Vec3(200, 0, 0), z = new Vec3(0, 0, 1), zero = new Vec3();
        double rocker0 = Math.Atan2(B.Y, B.X - 200) * 180 / Math.PI;
        using (Mechanism m = new Mechanism())
        {
            BodyId crank = m.AddBody("crank", zero), coupler = m.AddBody("coupler", A), rocker = m.AddBody("rocker", O4);
            JointId motor = m.AddJoint("motor", JointType.Revolute, BodyId.World, crank, zero, zero, z, default(Vec3), 60);
            m.AddJoint("crank_coupler", JointType.Revolute, crank, coupler, A, zero, z);
            m.AddJoint("coupler_rocker", JointType.Revolute, coupler, rocker, Sub(B, A), Sub(B, O4), z);
            JointId rockerJoint = m.AddJoint("rocker_ground", JointType.Revolute, BodyId.World, rocker, O4, zero, z, default(Vec3), rocker0);
            double sign = Math.Abs(Wrap(Freudenstein(60, 1) - rocker0)) < Math.Abs(Wrap(Freudenstein(60, -1) - rocker0)) ? 1 : -1;
            double worst = 0;
            for (int step = 0; step <= 360; step += 5)
            {
                m.SetDrive(motor, 60 + step);
                Check(m.Solve().IsConverged, "fourbar converged at crank " + (60 + step));
                worst = Math.Max(worst, Math.Abs(Wrap(m.GetValue(rockerJoint) - Freudenstein(60 + step, sign))));
            }
            Check(worst < 1e-6, "fourbar rocker within 1e-6 deg of Freudenstein (worst " + worst + ")");
            ValidationMessage[] messages;
            ValidationReport v = m.Validate(out messages);
            Check(v.GrublerDof == -2 && v.Mobility == 1 && v.LoopCount == 1, "fourbar Grubler -2, mobility 1");
            Check(messages.Length > 0 && messages[0].Text.Length > 0, "validation message text read");
            Check(m.FindJoint("coupler_rocker").Index == 2, "find joint by name");
        }
    }

    // ---- delta19 through the binding
    const double Rb = 200, La = 350, Lr = 800, h = 40, rp = 60, Alpha = 30 * Math.PI / 180;

    static Vec3 Add(Vec3 a, Vec3 b) { return new Vec3(a.X + b.X, a.Y + b.Y, a.Z + b.Z); }
    static Vec3 Scale(Vec3 a, double s) { return new Vec3(a.X * s, a.Y * s, a.Z * s); }
    static Vec3 Cross(Vec3 a, Vec3 b) { return new Vec3(a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X); }
    static double Dot(Vec3 a, Vec3 b) { return a.X * b.X + a.Y * b.Y + a.Z * b.Z; }
    static Vec3 Unit(Vec3 a) { return Scale(a, 1 / Math.Sqrt(Dot(a, a))); }

    class Delta { public Mechanism M; public BodyId Platform; public JointId[] Motors = new JointId[3]; public JointId Tcp; public double Zp; }

    static Delta BuildDelta()
    {
        Delta d = new Delta();
        Mechanism m = d.M = new Mechanism();
        double radial = Rb + La * Math.Cos(Alpha) - rp;
        d.Zp = -La * Math.Sin(Alpha) - Math.Sqrt(Lr * Lr - radial * radial);
        Vec3 C = new Vec3(0, 0, d.Zp), zero = new Vec3();
        BodyId baseBody = m.AddBody("base", zero, true);
        d.Platform = m.AddBody("platform", C);
        BodyId outer = m.AddBody("tele_outer", zero), inner = m.AddBody("tele_inner", C), tcp = m.AddBody("tcp", C);
        for (int i = 0; i < 3; ++i)
        {
            double phi = 2 * Math.PI * i / 3;
            Vec3 u = new Vec3(Math.Cos(phi), Math.Sin(phi), 0), t = new Vec3(-Math.Sin(phi), Math.Cos(phi), 0);
            Vec3 M = Scale(u, Rb), E = Add(M, Add(Scale(u, La * Math.Cos(Alpha)), new Vec3(0, 0, -La * Math.Sin(Alpha)))), P = Add(C, Scale(u, rp));
            BodyId arm = m.AddBody("arm_" + i, M);
            d.Motors[i] = m.AddJoint("motor_" + i, JointType.Revolute, baseBody, arm, M, zero, t);
            m.SetLimits(d.Motors[i], true, -45, 75);
            for (int s = 0; s < 2; ++s)
            {
                double side = s == 0 ? 1 : -1;
                Vec3 top = Add(E, Scale(t, side * h)), bottom = Add(P, Scale(t, side * h));
                BodyId rod = m.AddBody("rod_" + i + "_" + s, top);
                m.AddJoint(null, JointType.Universal, arm, rod, Sub(top, M), zero, t, Unit(Cross(t, Sub(P, E))));
                m.AddJoint(null, JointType.Spherical, rod, d.Platform, Sub(bottom, top), Sub(bottom, C), new Vec3(0, 0, 1));
            }
            m.SetDrive(d.Motors[i], 0);
        }
        m.AddJoint("tele_top", JointType.Universal, baseBody, outer, zero, zero, new Vec3(1, 0, 0), new Vec3(0, 1, 0));
        m.AddJoint("tele_slide", JointType.Prismatic, outer, inner, zero, zero, new Vec3(0, 0, -1));
        m.AddJoint("tele_bottom", JointType.Spherical, inner, d.Platform, zero, zero, new Vec3(0, 0, 1));
        d.Tcp = m.AddJoint("tcp_rot", JointType.Revolute, d.Platform, tcp, zero, zero, new Vec3(0, 0, 1));
        m.SetDrive(d.Tcp, 0);
        return d;
    }

    // Three-sphere intersection: the platform centre for motor angles q (deg).
    static Vec3 DeltaForward(double[] q)
    {
        Vec3[] s = new Vec3[3];
        for (int i = 0; i < 3; ++i)
        {
            double phi = 2 * Math.PI * i / 3, angle = Alpha + q[i] * Math.PI / 180;
            double r = Rb + La * Math.Cos(angle) - rp;
            s[i] = new Vec3(r * Math.Cos(phi), r * Math.Sin(phi), -La * Math.Sin(angle));
        }
        Vec3 ex = Unit(Sub(s[1], s[0]));
        double dd = Math.Sqrt(Dot(Sub(s[1], s[0]), Sub(s[1], s[0]))), ii = Dot(ex, Sub(s[2], s[0]));
        Vec3 ey = Unit(Sub(Sub(s[2], s[0]), Scale(ex, ii))), ez = Cross(ex, ey);
        double jj = Dot(ey, Sub(s[2], s[0])), x = dd / 2, y = (ii * ii + jj * jj) / (2 * jj) - ii / jj * x, z = Math.Sqrt(Lr * Lr - x * x - y * y);
        Vec3 a = Add(s[0], Add(Scale(ex, x), Add(Scale(ey, y), Scale(ez, z)))), b = Add(s[0], Add(Scale(ex, x), Add(Scale(ey, y), Scale(ez, -z))));
        return a.Z < b.Z ? a : b;
    }

    static void Delta19FollowsClosedForm()
    {
        Delta d = BuildDelta();
        using (d.M)
        {
            ValidationMessage[] messages;
            ValidationReport v = d.M.Validate(out messages);
            Check(v.JointCount == 19 && v.Mobility == 4 && v.UndrivenDof == 0, "delta19 validation: 19 joints, mobility 4");
            Pose[] poses = new Pose[d.M.BodyCount];
            double worst = 0;
            for (int k = 0; k < 200; k += 4)
            {
                double[] q = new double[3];
                for (int i = 0; i < 3; ++i) q[i] = 20 * Math.Sin(2 * Math.PI * k / 200 + 2 * Math.PI * i / 3);
                d.M.SetDriveValues(new[] { d.Motors[0].Index, d.Motors[1].Index, d.Motors[2].Index, d.Tcp.Index },
                                   new[] { q[0], q[1], q[2], 90 * Math.Sin(2 * Math.PI * k / 400) });
                Check(d.M.Solve().IsConverged, "delta19 converged at step " + k);
                Check(d.M.GetBodyPoses(poses) == poses.Length, "bulk pose read");
                Vec3 p = poses[d.Platform.Index].Position;
                worst = Math.Max(worst, Math.Sqrt(Dot(Sub(p, DeltaForward(q)), Sub(p, DeltaForward(q)))));
                Check(Math.Abs(poses[d.Platform.Index].Rotation.W) > 1 - 1e-12, "platform orientation kept");
            }
            Check(worst < 1e-6, "delta19 platform within 1e-6 mm of the closed form (worst " + worst + ")");
        }
    }

    static void Delta19InverseRoundTrip()
    {
        Delta d = BuildDelta();
        using (d.M)
        {
            double[] q = { 12, -7, 3 };
            for (int i = 0; i < 3; ++i) d.M.SetDrive(d.Motors[i], q[i]);
            d.M.Solve();
            Vec3 reached = d.M.GetPose(d.Platform).Position;
            d.M.SetDrive(d.Motors[0], 0);
            d.M.Solve();
            double[] values = new double[d.M.ActiveJoints().Length];
            Check(d.M.SolveInverse(d.Platform, new Vec3(), reached, values), "reachable");
            for (int i = 0; i < 3; ++i) Check(Math.Abs(values[i] - q[i]) < 1e-6, "inverse motor " + i + ": " + values[i]);
            Check(!d.M.DriveToPosition(d.Platform, new Vec3(), new Vec3(0, 0, -3000)), "far target unreachable");
        }
    }

    static void Delta19SnapshotRoundTrip()
    {
        Delta d = BuildDelta(), twin = BuildDelta();
        using (d.M)
        using (twin.M)
        {
            Action<Delta, int> step = (delta, k) =>
            {
                double s = 20 * Math.Sin(0.05 * k);
                delta.M.SetDriveValues(new[] { delta.Motors[0].Index, delta.Motors[1].Index, delta.Motors[2].Index }, new[] { s, -s, 0.5 * s });
                delta.M.Solve();
            };
            for (int k = 0; k < 20; ++k) { step(d, k); step(twin, k); }
            byte[] snapshot = d.M.SaveState();
            for (int k = 0; k < 30; ++k) step(d, 7 * k);
            d.M.RestoreState(snapshot);
            Pose[] a = new Pose[d.M.BodyCount], b = new Pose[twin.M.BodyCount];
            for (int k = 20; k < 100; ++k)
            {
                step(d, k);
                step(twin, k);
                d.M.GetBodyPoses(a);
                twin.M.GetBodyPoses(b);
                for (int i = 0; i < a.Length; ++i)
                    Check(a[i].Position.X == b[i].Position.X && a[i].Position.Y == b[i].Position.Y && a[i].Position.Z == b[i].Position.Z &&
                          a[i].Rotation.W == b[i].Rotation.W, "restored delta19 as its twin at step " + k + ", body " + i);
            }
            var readouts = new JointReadout[d.M.JointCount];
            Check(d.M.GetJointReadouts(readouts) == readouts.Length, "a readout per joint");
            foreach (JointReadout r in readouts)
                Check(r.ResidualMm < 1e-9 && r.StructSize == (uint)Marshal.SizeOf(typeof(JointReadout)), "a closed delta19's joints hold");
            Vec3 pa = readouts[d.Motors[0].Index].AnchorA, pb = readouts[d.Motors[0].Index].AnchorB;
            Check(Math.Abs(pa.X - pb.X) + Math.Abs(pa.Y - pb.Y) + Math.Abs(pa.Z - pb.Z) < 1e-9, "a motor's anchors meet");
            int segmentCount, pointCount, labelCount;
            d.M.DebugDraw(0, 0, null, null, null, out segmentCount, out pointCount, out labelCount);
            var segments = new DrawSegment[segmentCount];
            var points = new DrawPoint[pointCount];
            var labels = new DrawLabel[labelCount];
            d.M.DebugDraw(0, 0, segments, points, labels, out segmentCount, out pointCount, out labelCount);
            Check(pointCount == 2 * readouts.Length, "two anchors drawn per joint");
            foreach (DrawPoint p in points)
            {
                Vec3 anchor = (p.Style & Draw.BodyA) != 0 ? readouts[p.Joint].AnchorA : readouts[p.Joint].AnchorB;
                Check(p.At.X == anchor.X && p.At.Y == anchor.Y && p.At.Z == anchor.Z, "an anchor drawn where the readout has it");
            }
            bool labelled = false;
            for (int i = 0; i < labels.Length; ++i) labelled |= Mechanism.LabelText(labels, i).EndsWith(" deg");
            Check(labelled, "a joint's value labelled in degrees");
            snapshot[snapshot.Length - 1] ^= 1;
            bool raised = false;
            try { d.M.RestoreState(snapshot); }
            catch (KjException e) { raised = e.Message.Contains("damaged"); }
            Check(raised, "a damaged snapshot raises with the library's message");
        }
    }

    static void GizmoLinesMapTheDrawing()
    {
        Delta d = BuildDelta();
        using (d.M)
        {
            d.M.Solve();
            Pose moved = d.M.GetPose(d.Platform);
            moved.Position.Z += 2;  // the platform's joints open by 2 mm
            d.M.SetPose(d.Platform, moved);
            var gizmos = new KinematicJoints.Unity.GizmoLines();
            int selected = d.Motors[0].Index;
            gizmos.Update(d.M, selected);
            int segmentCount, pointCount, labelCount;
            d.M.DebugDraw(Draw.NoLabels, 0, null, null, null, out segmentCount, out pointCount, out labelCount);
            Check(gizmos.Count == segmentCount, "a line per segment: " + gizmos.Count + " of " + segmentCount);
            var readouts = new JointReadout[d.M.JointCount];
            d.M.GetJointReadouts(readouts);
            int dashed = 0, sides = 0;
            for (int i = 0; i < gizmos.Count; ++i)
            {
                var line = gizmos.Lines[i];
                bool open = line.Joint >= 0 && readouts[line.Joint].Open != 0;
                Check(line.Dashed == open || line.Joint < 0, "dashed exactly where the joint is open, line " + i);
                if (line.Dashed) ++dashed;
                bool side = line.Colour == KinematicJoints.Unity.GizmoColour.BodyA || line.Colour == KinematicJoints.Unity.GizmoColour.BodyB;
                Check(!side || line.Joint == selected, "only the selected joint's sides are coloured");
                if (side) ++sides;
            }
            Check(dashed > 0 && sides > 0, "open lines " + dashed + ", coloured sides " + sides);
            // A gap runs anchor to anchor: Unity's x is the library's x, y its z, z its y, in metres.
            bool gapChecked = false;
            for (int i = 0; i < gizmos.Count && !gapChecked; ++i)
            {
                var line = gizmos.Lines[i];
                if (!line.Dashed) continue;
                Vec3 a = readouts[line.Joint].AnchorA;
                if (Math.Abs(line.From.x - a.X / 1000) < 1e-15 && Math.Abs(line.From.y - a.Z / 1000) < 1e-15 && Math.Abs(line.From.z - a.Y / 1000) < 1e-15)
                    gapChecked = true;
            }
            Check(gapChecked, "an open joint's line starts at its anchor A in Unity's frame");
        }
    }

    static void BadCallsRaise()
    {
        using (Mechanism m = new Mechanism())
        {
            BodyId b = m.AddBody("link", new Vec3());
            try
            {
                m.AddJoint("self", JointType.Revolute, b, b, new Vec3(), new Vec3(), new Vec3(0, 0, 1));
                Check(false, "a joint to itself raises");
            }
            catch (KjException e)
            {
                Check(e.Status == Status.InvalidArgument, "status InvalidArgument");
                Check(e.Message.Contains("two different bodies") && e.Message.StartsWith("kj_mechanism_add_joint"), "library message: " + e.Message);
            }
            try
            {
                m.SetDrive(new JointId(7), 1);
                Check(false, "unknown joint raises");
            }
            catch (KjException e) { Check(e.Status == Status.OutOfRange && e.Message.Contains("not a joint"), e.Message); }
            try
            {
                m.GetBodyPoses(new Pose[0]);
                Check(false, "too small an array raises");
            }
            catch (KjException e) { Check(e.Status == Status.Capacity, e.Message); }
            try
            {
                // Not from JointDefaults(): the library's init check must see it, and refuse it.
                m.AddJoint("unprepared", new JointDef { Type = JointType.Revolute, BodyA = -1, BodyB = b.Index, AxisA = new Vec3(0, 0, 1) });
                Check(false, "a def not made by JointDefaults raises");
            }
            catch (KjException e) { Check(e.Status == Status.StructSize && e.Message.Contains("_init"), "unprepared def: " + e.Message); }
            Check(m.JointCount == 0 && m.BodyCount == 1, "failed calls changed nothing");
        }
    }

    // Every output struct is asked for at the binding's own size and arrives whole (a struct left at
    // StructSize 0 gets only the first release's bytes, and its later fields read as zeros).
    static void OutputsArriveWhole()
    {
        using (Mechanism m = new Mechanism())
        {
            BodyId crank = m.AddBody("crank", new Vec3());
            JointId pivot = m.AddJoint("pivot", JointType.Revolute, BodyId.World, crank, new Vec3(), new Vec3(), new Vec3(0, 0, 1));
            m.SetDrive(pivot, 10);
            Check(m.Solve().StructSize == Marshal.SizeOf(typeof(SolveReport)), "solve report");
            Check(m.Assemble().StructSize == Marshal.SizeOf(typeof(AssemblyReport)), "assembly report");
            Check(m.GetState(pivot).StructSize == Marshal.SizeOf(typeof(JointState)), "joint state");
            ValidationMessage[] messages;
            Check(m.Validate(out messages).StructSize == Marshal.SizeOf(typeof(ValidationReport)), "validation report");
            SolverSettings s = m.Settings;
            Check(s.StructSize == Marshal.SizeOf(typeof(SolverSettings)) && s.MaxIterations == 50, "settings read back whole");
            m.Settings = s;  // and set again as read
        }
    }

    static void DisposalIsSafe()
    {
        Mechanism m = new Mechanism();
        m.Dispose();
        m.Dispose();
        try { m.Solve(); Check(false, "disposed mechanism refuses calls"); }
        catch (ObjectDisposedException) { Check(true, "disposed"); }
        for (int i = 0; i < 200; ++i) new Mechanism().AddBody("b", new Vec3());  // left to the finalizer
        GC.Collect();
        GC.WaitForPendingFinalizers();
        using (Mechanism fresh = new Mechanism()) Check(fresh.BodyCount == 0, "library usable after finalizers ran");
    }

    // A body on a driven joint that a spherical joint also pins to the world cannot move: the whole
    // drive is missed, in the drive's own unit, with the chain whole.
    static void ResidualsByUnit()
    {
        foreach (int type in new[] { JointType.Prismatic, JointType.Revolute })
        {
            using (var m = new Mechanism())
            {
                BodyId body = m.AddBody("pinned", new Vec3());
                JointId driven = m.AddJoint("driven", type, BodyId.World, body, new Vec3(), new Vec3(), new Vec3(1, 0, 0));
                m.AddJoint("pin", JointType.Spherical, BodyId.World, body, new Vec3(0, 30, 0), new Vec3(0, 30, 0), new Vec3());
                m.SetDrive(driven, 25);
                SolveReport r = m.Solve();
                double missed = 25 - m.GetValue(driven);
                bool prismatic = type == JointType.Prismatic;
                Check(!r.IsConverged && r.StructSize == 136, "solve report of today's size, not converged");
                Check(missed > 24, "the pinned body stays put: " + missed);
                Check(Math.Abs((prismatic ? r.DrivePositionMm : r.DriveAngleDeg) - missed) < 1e-9, "the miss in the drive's unit");
                Check((prismatic ? r.DriveAngleDeg : r.DrivePositionMm) == 0, "nothing in the other unit");
                Check(r.StructuralPositionMm < 1e-9 && r.StructuralAngleDeg < 1e-9, "the chain whole");
                Check(m.LastReport.DrivePositionMm == r.DrivePositionMm, "LastReport carries the split too");
            }
        }
    }

    static void BatchMatchesSolvingAlone()
    {
        var alone = new List<Delta>();
        var batched = new List<Delta>();
        for (int j = 0; j < 5; ++j) { alone.Add(BuildDelta()); batched.Add(BuildDelta()); }
        var list = new List<Mechanism>();
        foreach (Delta d in batched) list.Add(d.M);
        ulong[] ids = new ulong[list.Count];
        SolveReport[] reports = new SolveReport[list.Count];
        Pose[] a = new Pose[alone[0].M.BodyCount], b = new Pose[a.Length];
        bool identical = true;
        for (int k = 0; k < 40; k += 2)
        {
            for (int j = 0; j < 5; ++j)
            {
                foreach (Delta d in new[] { alone[j], batched[j] })
                {
                    for (int i = 0; i < 3; ++i) d.M.SetDrive(d.Motors[i], 15 * Math.Sin(2 * Math.PI * k / 200 + 2 * Math.PI * i / 3 + j));
                }
                alone[j].M.Solve();
            }
            Mechanism.SolveBatch(list, ids, 2, reports);
            for (int j = 0; j < 5; ++j)
            {
                Check(reports[j].IsConverged && reports[j].StructSize == 136, "batched delta converged, reports at today's stride");
                alone[j].M.GetBodyPoses(a);
                batched[j].M.GetBodyPoses(b);
                for (int p = 0; p < a.Length; ++p)
                {
                    identical &= a[p].Position.X == b[p].Position.X && a[p].Position.Y == b[p].Position.Y && a[p].Position.Z == b[p].Position.Z &&
                                 a[p].Rotation.X == b[p].Rotation.X && a[p].Rotation.W == b[p].Rotation.W;
                }
            }
        }
        Check(identical, "batch poses bit-identical to solving alone");
        foreach (Delta d in alone) d.M.Dispose();
        foreach (Delta d in batched) d.M.Dispose();
    }

    // ---- Unity conversions
    static double[] Rotate(double x, double y, double z, double w, double[] v)
    {
        // v' = v + 2w (q x v) + 2 q x (q x v)
        double[] q = { x, y, z };
        double[] c1 = { q[1] * v[2] - q[2] * v[1], q[2] * v[0] - q[0] * v[2], q[0] * v[1] - q[1] * v[0] };
        double[] c2 = { q[1] * c1[2] - q[2] * c1[1], q[2] * c1[0] - q[0] * c1[2], q[0] * c1[1] - q[1] * c1[0] };
        return new[] { v[0] + 2 * w * c1[0] + 2 * c2[0], v[1] + 2 * w * c1[1] + 2 * c2[1], v[2] + 2 * w * c1[2] + 2 * c2[2] };
    }

    // The Unity layer's unit rules are the library's joint table: each type's lengths are exactly the
    // coordinates the library reads in mm (kj_coordinate_state.is_angle says so for each scalar one).
    static void JointTypesComeFromTheLibrary()
    {
        var names = new HashSet<string>();
        for (int type = 0; type < JointType.Count; ++type)
        {
            JointTypeInfo info = JointTypes.Info(type);
            names.Add(JointTypes.Name(type));
            Check(info.Type == type && info.CoordinateCount >= 1 && info.CoordinateCount <= 5, "type " + type + " info read");
            using (Mechanism m = new Mechanism())
            {
                BodyId body = m.AddBody("body", new Vec3());
                JointDef def = Mechanism.JointDefaults();
                def.Type = type;
                def.BodyA = BodyId.World.Index;
                def.BodyB = body.Index;
                def.AnchorB = type == JointType.Distance ? new Vec3(0, 0, -10) : new Vec3();
                def.AxisA = new Vec3(0, 0, 1);
                def.AxisB = new Vec3(1, 0, 0);
                def.Lead = 5;  // a screw's
                JointId joint = m.AddJoint("joint", def);
                for (int c = 0; c < info.ScalarCoordinateCount; ++c)
                    Check((m.GetCoordinateState(joint, c).IsAngle == 0) == UnityFrames.CoordinateSlides(type, c), JointTypes.Name(type) + " coordinate " + c + " unit");
            }
        }
        Check(names.Count == JointType.Count, "ten distinct type names");
        Check(UnityFrames.Slides(JointType.PointOnLine) && !UnityFrames.Slides(JointType.Screw) && UnityFrames.ValueCoordinate(JointType.Planar) == 2,
              "point-on-line slides, a screw turns, a planar joint's value is its angle");
        try { JointTypes.Info(42); Check(false, "an unknown type raises"); }
        catch (KjException e) { Check(e.Status == Status.InvalidArgument && e.Message.Contains("not a known joint type"), e.Message); }
    }

    static void UnityFramesAreConsistent()
    {
        UnityVector p = new UnityVector(0.25, 1.5, -0.75);
        UnityVector back = UnityFrames.Position(UnityFrames.Position(p));
        Check(Math.Abs(back.x - p.x) + Math.Abs(back.y - p.y) + Math.Abs(back.z - p.z) < 1e-15, "position round trip");
        Vec3 lib = UnityFrames.Position(p);
        Check(lib.X == 250 && lib.Y == -750 && lib.Z == 1500, "Unity y up becomes z up, metres become mm");
        // Rotating then converting equals converting then rotating.
        double s = Math.Sin(0.35), c = Math.Cos(0.35);
        UnityRotation uq = new UnityRotation(0.3 * s, 0.5 * s, Math.Sqrt(1 - 0.34) * s, c);
        double[] v = { 0.2, -0.4, 0.9 };
        double[] rotatedUnity = Rotate(uq.x, uq.y, uq.z, uq.w, v);
        Vec3 expected = UnityFrames.Direction(new UnityVector(rotatedUnity[0], rotatedUnity[1], rotatedUnity[2]));
        Quat lq = UnityFrames.Rotation(uq);
        Vec3 lv = UnityFrames.Direction(new UnityVector(v[0], v[1], v[2]));
        double[] rotatedLib = Rotate(lq.X, lq.Y, lq.Z, lq.W, new[] { lv.X, lv.Y, lv.Z });
        Check(Math.Abs(rotatedLib[0] - expected.X) + Math.Abs(rotatedLib[1] - expected.Y) + Math.Abs(rotatedLib[2] - expected.Z) < 1e-12,
              "rotations commute with the frame change");
        Check(UnityFrames.JointValue(JointType.Revolute, 30) == -30 && UnityFrames.JointValue(JointType.Prismatic, 500) == 500,
              "joint values: angles change sign, millimetres stay");
        Vec3 anchor = UnityFrames.InspectorPoint(new UnityVector(250, 1500, -750));
        Check(anchor.X == 250 && anchor.Y == -750 && anchor.Z == 1500, "an inspector point (mm) swaps its axes and keeps its numbers");
        // A scene saved in metres: lengths scale by 1000 once, angles stay; a rack of 0.1 m per turn of
        // its pinion is 100 mm per turn, a linear coupling of a slide to an angle 1 deg per m 0.001 per mm.
        float ratio = 0.1f, offset = 0.02f;
        UnityFrames.CouplingFromLegacyUnits(false, true, ref ratio, ref offset);
        Check(Math.Abs(ratio - 100) < 1e-4 && Math.Abs(offset - 20) < 1e-4, "legacy rack and pinion " + ratio + ", " + offset);
        ratio = 1f;
        offset = 3f;
        UnityFrames.CouplingFromLegacyUnits(true, false, ref ratio, ref offset);
        Check(Math.Abs(ratio - 0.001) < 1e-9 && offset == 3f, "legacy slide to angle " + ratio + ", " + offset);
        Check(UnityFrames.FromLegacyUnits(true, 0.25f) == 250f && UnityFrames.FromLegacyUnits(false, 0.25f) == 0.25f, "legacy lengths and angles");
        double lower, upper;
        UnityFrames.Limits(JointType.Revolute, -10, 40, out lower, out upper);
        Check(lower == -40 && upper == 10, "revolute limits stay ordered");
    }

    // The fourbar laid out in Unity's x-y plane (axes along Unity z), built from component data.
    static void UnityBuiltFourbar()
    {
        Vec3 A;
        Vec3 B = UpperPin(out A);
        Func<Vec3, UnityVector> m = v => new UnityVector(v.X / 1000, v.Y / 1000, v.Z / 1000);  // mm in the x-y plane, as Unity metres
        Func<Vec3, UnityVector> mm = v => new UnityVector(v.X, v.Y, v.Z);                     // an anchor: the inspector's mm
        UnityVector axis = new UnityVector(0, 0, 1);
        Vec3 O4 = new Vec3(200, 0, 0);
        double rocker0 = Math.Atan2(B.Y, B.X - 200) * 180 / Math.PI;
        var bodies = new List<BodyData>
        {
            new BodyData { Name = "frame", IsFixed = true }, new BodyData { Name = "crank" },
            new BodyData { Name = "coupler", Position = m(A) }, new BodyData { Name = "rocker", Position = m(O4) },
        };
        var joints = new List<JointData>
        {
            new JointData { Name = "motor", BodyA = "frame", BodyB = "crank", AxisA = axis, Driven = true, DriveValue = 0 },
            new JointData { Name = "crank_coupler", BodyA = "crank", BodyB = "coupler", AnchorA = mm(A), AxisA = axis },
            new JointData { Name = "coupler_rocker", BodyA = "coupler", BodyB = "rocker", AnchorA = mm(Sub(B, A)), AnchorB = mm(Sub(B, O4)), AxisA = axis },
            new JointData { Name = "rocker_ground", BodyA = "frame", BodyB = "rocker", AnchorA = mm(O4), AxisA = axis },
        };
        using (BuiltMechanism built = MechanismBuilder.Build(bodies, joints))
        {
            double sign = Math.Abs(Wrap(Freudenstein(60, 1) - rocker0)) < Math.Abs(Wrap(Freudenstein(60, -1) - rocker0)) ? 1 : -1;
            double worst = 0;
            var list = new List<BuiltMechanism> { built };
            var reports = new SolveReport[1];
            UnityVector[] positions = new UnityVector[4];
            UnityRotation[] rotations = new UnityRotation[4];
            for (int step = 0; step <= 360; step += 10)
            {
                built.SetDrive("motor", step);  // Unity's angle: from the assembled 60 deg
                SceneSolver.SolveAll(list, reports);
                Check(reports[0].IsConverged, "Unity fourbar converged at " + step);
                // In Unity's numbers the crank turns x towards y: the rocker follows Freudenstein there.
                double rocker = rocker0 + built.JointValue("rocker_ground");
                worst = Math.Max(worst, Math.Abs(Wrap(rocker - Freudenstein(60 + step, sign))));
                built.ReadPoses(positions, rotations);
                Check(Math.Abs(positions[2].z) < 1e-12, "coupler stays in Unity's x-y plane");
            }
            Check(worst < 1e-6, "Unity-built fourbar within 1e-6 deg (worst " + worst + ")");
        }
        try
        {
            MechanismBuilder.Build(bodies, new List<JointData> { new JointData { Name = "bad", BodyB = "missing" } });
            Check(false, "unknown body in component data raises");
        }
        catch (ArgumentException e) { Check(e.Message.Contains("missing"), e.Message); }
    }

    // In Unity's frame: a pinion turning about Unity y drives a rack along x by 100 mm per turn, and a nut
    // on a screw of 4 mm per turn climbs Unity y as its own joint turns; the scene reads metres.
    static void UnityBuiltRackAndScrew()
    {
        UnityVector up = new UnityVector(0, 1, 0), along = new UnityVector(1, 0, 0);
        var bodies = new List<BodyData>
        {
            new BodyData { Name = "frame", IsFixed = true }, new BodyData { Name = "pinion" },
            new BodyData { Name = "rack", Position = new UnityVector(0, 0, 0.02) }, new BodyData { Name = "nut", Position = new UnityVector(0.5, 0, 0) },
        };
        var joints = new List<JointData>
        {
            new JointData { Name = "spin", BodyA = "frame", BodyB = "pinion", AxisA = up, Driven = true, DriveValue = 0 },
            new JointData { Name = "track", BodyA = "frame", BodyB = "rack", AnchorA = new UnityVector(0, 0, 20), AxisA = along, Type = JointType.Prismatic },
            new JointData { Name = "thread", BodyA = "frame", BodyB = "nut", AnchorA = new UnityVector(500, 0, 0), AxisA = up, Type = JointType.Screw,
                            Lead = 4, Driven = true, DriveValue = 0 },
        };
        var couplings = new List<CouplingData>
        {
            new CouplingData { Name = "mesh", Type = CouplingType.RackAndPinion, JointA = "spin", JointB = "track", Ratio = 100 },
        };
        using (BuiltMechanism built = MechanismBuilder.Build(bodies, joints, couplings))
        {
            Check(built.Mechanism.CouplingCount == 1, "one coupling built");
            var list = new List<BuiltMechanism> { built };
            var reports = new SolveReport[1];
            UnityVector[] positions = new UnityVector[4];
            UnityRotation[] rotations = new UnityRotation[4];
            foreach (double turn in new[] { 90.0, 450.0, -200.0 })
            {
                built.SetDrive("spin", turn);
                built.SetDrive("thread", turn);
                SceneSolver.SolveAll(list, reports);
                Check(reports[0].IsConverged, "rack and screw converged at " + turn);
                built.ReadPoses(positions, rotations);
                Check(Math.Abs(built.JointValue("track") - 100 * turn / 360) < 1e-9, "the rack moves 100 mm per turn in Unity's sense");
                Check(Math.Abs(positions[2].x - 0.1 * turn / 360) < 1e-12, "the rack's position follows");
                Check(Math.Abs(positions[3].y - 0.004 * turn / 360) < 1e-12, "the nut climbs 4 mm per turn in Unity's sense of turn");
            }
        }
        try
        {
            MechanismBuilder.Build(bodies, joints, new List<CouplingData> { new CouplingData { Name = "loose", JointA = "spin", JointB = "nowhere" } });
            Check(false, "unknown joint in coupling data raises");
        }
        catch (ArgumentException e) { Check(e.Message.Contains("nowhere"), e.Message); }
        try
        {
            MechanismBuilder.Build(bodies, joints, new List<CouplingData> { new CouplingData { Name = "half", JointA = "spin" } });
            Check(false, "a coupling without its joint B raises");
        }
        catch (ArgumentException e) { Check(e.Message.Contains("'half' is missing one of its two joints"), e.Message); }
    }

    // A telescope (cylindrical, its slide driven, Coordinate 1) and a table (planar, its x driven and
    // limited to 0 .. 300 mm): each moves its body by the value, read in Unity's metres; the joint
    // calls refuse them and name their coordinates.
    static void UnityBuiltCoordinates()
    {
        UnityVector up = new UnityVector(0, 1, 0);
        var bodies = new List<BodyData> { new BodyData { Name = "tube" }, new BodyData { Name = "table", Position = new UnityVector(1, 0, 0) } };
        var joints = new List<JointData>
        {
            new JointData { Name = "telescope", BodyB = "tube", AxisA = up, Type = JointType.Cylindrical, Coordinate = 1, Driven = true, DriveValue = 0 },
            new JointData { Name = "slideway", BodyB = "table", AnchorA = new UnityVector(1000, 0, 0), AxisA = up, Type = JointType.Planar, Coordinate = 0,
                            UseLimits = true, LowerLimit = 0, UpperLimit = 300, Driven = true, DriveValue = 0 },
        };
        using (BuiltMechanism built = MechanismBuilder.Build(bodies, joints))
        {
            JointId telescope = built.Joints["telescope"], slideway = built.Joints["slideway"];
            Check(built.Mechanism.ScalarCoordinateCount(telescope) == 2 && built.Mechanism.ScalarCoordinateCount(slideway) == 3, "two and three coordinates");
            UnityVector[] positions = new UnityVector[2];
            UnityRotation[] rotations = new UnityRotation[2];
            built.SetDrive("telescope", 250);
            built.SetDrive("slideway", 200);
            Check(built.Mechanism.Solve().IsConverged, "telescope and table converged");
            built.ReadPoses(positions, rotations);
            Check(Math.Abs(positions[0].y - 0.25) < 1e-12, "the tube rises by its slide: " + positions[0].y);
            Check(Math.Abs(built.JointValue("telescope") - 250) < 1e-9, "the telescope reads its slide back in mm");
            double moved = Math.Sqrt(Math.Pow(positions[1].x - 1, 2) + Math.Pow(positions[1].z, 2));
            Check(Math.Abs(moved - 0.2) < 1e-12 && Math.Abs(positions[1].y) < 1e-12, "the table moves 0.2 m in its plane: " + moved);
            built.SetDrive("slideway", 500);
            built.Mechanism.Solve();
            CoordinateState x = built.Mechanism.GetCoordinateState(slideway, 0);
            Check(x.DriveClamped == 1 && Math.Abs(x.Value - 300) < 1e-9 && x.UseLimits == 1 && x.IsAngle == 0, "x clamped at its 300 mm limit: " + x.Value);
            try
            {
                built.Mechanism.SetDrive(telescope, 10);
                Check(false, "the joint call on a cylindrical joint raises");
            }
            catch (KjException e) { Check(e.Status == Status.InvalidState && e.Message.Contains("1 (slide)"), e.Message); }
            try
            {
                built.Mechanism.SetCoordinateDrive(slideway, 3, 1);
                Check(false, "coordinate 3 of a planar joint raises");
            }
            catch (KjException e) { Check(e.Status == Status.OutOfRange && e.Message.Contains("2 (angle)"), e.Message); }
        }
    }

    // A slider-crank (crank 50, rod 150) as a JSON file: the crank driven, the slider on x.
    const string SliderCrankJson = "{\"bodies\": [{\"name\": \"crank\"}, {\"name\": \"rod\", \"position\": [0, 50, 0]}, {\"name\": \"slider\", \"position\": [141.42135623730951, 0, 0]}]," +
        "\"joints\": [{\"name\": \"crank_pivot\", \"type\": \"revolute\", \"body_b\": \"crank\", \"drive\": 0}," +
        "{\"type\": \"revolute\", \"body_a\": \"crank\", \"body_b\": \"rod\", \"anchor_a\": [0, 50, 0]}," +
        "{\"type\": \"revolute\", \"body_a\": \"rod\", \"body_b\": \"slider\", \"anchor_a\": [141.42135623730951, -50, 0]}," +
        "{\"name\": \"slide\", \"type\": \"prismatic\", \"body_b\": \"slider\", \"anchor_a\": [141.42135623730951, 0, 0], \"axis_a\": [1, 0, 0]}]}";

    // The slider-crank with its rod and slider thrown 80 mm off: Assemble closes it onto
    // x = r cos(th) + sqrt(l^2 - r^2 sin^2(th)) (measured from assembly).
    static void AssemblyClosesSliderCrank()
    {
        using (Mechanism m = Mechanism.FromJson(SliderCrankJson))
        {
            JointId crank = m.FindJoint("crank_pivot"), slide = m.FindJoint("slide");
            foreach (string name in new[] { "rod", "slider" })
            {
                BodyId body = m.FindBody(name);
                Pose p = m.GetPose(body);
                p.Position.X += 80.0;
                p.Position.Z -= 60.0;
                m.SetPose(body, p);
            }
            m.SetDrive(crank, 50.0);
            AssemblyReport report = m.Assemble();
            Check(report.IsClosed && report.OpenGroupCount == 0, "assembly closes it");
            double th = (90.0 + 50.0) * Math.PI / 180.0;
            double x = 50 * Math.Cos(th) + Math.Sqrt(150 * 150 - 2500 * Math.Sin(th) * Math.Sin(th)) - Math.Sqrt(150 * 150 - 2500);
            Check(Math.Abs(m.GetValue(slide) - x) < 1e-9, "slider-crank closed form after assembly: " + m.GetValue(slide) + " vs " + x);
        }
    }

    // The slider's velocity x' = -r w sin(th) (1 + r cos(th) / sqrt(l^2 - r^2 sin^2(th))), the crank's
    // angle th measured from +x (the crank is assembled at 90 deg).
    static void SliderCrankVelocities()
    {
        using (Mechanism m = Mechanism.FromJson(SliderCrankJson))
        {
            JointId crank = m.FindJoint("crank_pivot"), slide = m.FindJoint("slide");
            BodyId slider = m.FindBody("slider");
            var twists = new Twist[m.BodyCount];
            for (int step = 0; step <= 360; step += 30)
            {
                m.SetDrive(crank, step);
                Check(m.Solve().IsConverged, "solve at " + step);
                VelocityReport report = m.SolveVelocities(new[] { 60.0 });
                Check(report.IsMet, "the rate is met at " + step);
                double th = (90.0 + step) * Math.PI / 180.0, w = 60.0 * Math.PI / 180.0, s = Math.Sin(th);
                double expected = -50 * w * s * (1 + 50 * Math.Cos(th) / Math.Sqrt(150 * 150 - 2500 * s * s));
                Check(Math.Abs(m.GetRate(slide) - expected) < 1e-8, "slider rate " + m.GetRate(slide) + " vs " + expected);
                Check(m.GetVelocities(twists) == twists.Length && Math.Abs(twists[slider.Index].Linear.X - expected) < 1e-8, "slider body velocity");
                Check(Math.Abs(m.GetVelocity(m.FindBody("crank")).Angular.Z - 60.0) < 1e-9, "the crank turns at its rate");
                // x'' = x_tt w^2 + x_t a for the crank's acceleration a.
                Check(m.SolveAccelerations(new[] { -40.0 }).IsMet, "the acceleration is met at " + step);
                double a = -40.0 * Math.PI / 180.0, c = Math.Cos(th), root = Math.Sqrt(150 * 150 - 2500 * s * s);
                double xt = -50 * s - 2500 * s * c / root;
                double xtt = -50 * c - 2500 * (c * c - s * s) / root - 2500.0 * 2500.0 * s * s * c * c / (root * root * root);
                double expectedAcceleration = xtt * w * w + xt * a;
                Check(Math.Abs(m.GetJointAcceleration(slide) - expectedAcceleration) < 1e-8, "slider acceleration " + m.GetJointAcceleration(slide) + " vs " + expectedAcceleration);
                Check(m.GetAccelerations(twists) == twists.Length && Math.Abs(twists[slider.Index].Linear.X - expectedAcceleration) < 1e-8, "slider body acceleration");
                Check(Math.Abs(m.GetAcceleration(m.FindBody("crank")).Angular.Z + 40.0) < 1e-9, "the crank accelerates as driven");
            }
            BodyId crankBody = m.FindBody("crank");
            var column = new double[3];
            Vec3 pin = new Vec3 { X = 0, Y = 50, Z = 0 };
            Check(m.GetPointJacobian(crankBody, pin, column) == 1, "one active coordinate, one column");
            Vec3 pinVelocity = m.GetPointVelocity(crankBody, pin);
            Check(Math.Abs(60.0 * column[0] - pinVelocity.X) < 1e-9 && Math.Abs(60.0 * column[1] - pinVelocity.Y) < 1e-9, "the column times the rate is the pin's velocity");
            var rate = new double[1];
            Check(m.DriveRatesForPointVelocity(crankBody, pin, pinVelocity, rate) && Math.Abs(rate[0] - 60.0) < 1e-9, "the pin's velocity asks for the rate back");
            SingularityReport singularity = m.GetSingularity(crankBody, pin, false);
            Check(singularity.ConstraintMeasure > 1e-3 && singularity.InverseMeasure > 1e-3, "the slider-crank away from its singularities");
            Check(singularity.InverseDriveCount == 1 && singularity.InverseDrives[0] == 0, "the crank, the only active coordinate, takes part");
            bool raised = false;
            try { m.SolveVelocities(new[] { 1.0, 2.0 }); }
            catch (KjException e) { raised = e.Message.Contains("active"); }
            Check(raised, "two rates for one active coordinate raise, naming the count");
        }
    }

    static void JsonRoundTrip()
    {
        using (Mechanism a = Mechanism.FromJson(SliderCrankJson))
        using (Mechanism b = Mechanism.FromJson(a.ToJson()))
        {
            Check(a.ToJson() == b.ToJson(), "saving a loaded file gives the same text");
            JointId crank = a.FindJoint("crank_pivot"), slide = a.FindJoint("slide");
            Check(b.JointName(slide) == "slide", "joint names survive the file");
            for (int k = 1; k <= 30; ++k)
            {
                a.SetDrive(crank, 7.0 * k);
                b.SetDrive(crank, 7.0 * k);
                Check(a.Solve().IsConverged && b.Solve().IsConverged, "both converge");
                Check(a.GetValue(slide) == b.GetValue(slide), "bit-identical solves at step " + k);
                double th = (90.0 + 7.0 * k) * Math.PI / 180.0;
                double x = 50 * Math.Cos(th) + Math.Sqrt(150 * 150 - 2500 * Math.Sin(th) * Math.Sin(th)) - Math.Sqrt(150 * 150 - 2500);
                Check(Math.Abs(a.GetValue(slide) - x) < 1e-9, "slider-crank closed form at step " + k);
            }
        }
        try
        {
            Mechanism.FromJson("{\"joints\": [{\"type\": \"hinge\"}]}");
            Check(false, "a bad file raises");
        }
        catch (KjException e)
        {
            Check(e.Message.Contains("/joints/0/type"), "the exception names the position: " + e.Message);
        }
    }
}
