// The C# face of a mechanism: owns its library id, raises KjException with the library's message.
using System;
using System.Collections.Generic;
using System.Runtime.InteropServices;

namespace KinematicJoints
{
    public class KjException : Exception
    {
        public readonly int Status;
        public KjException(int status, string message) : base(message) { Status = status; }

        public static void Check(int status)
        {
            if (status != KinematicJoints.Status.Ok) throw new KjException(status, Native.LastError());
        }
    }

    public struct BodyId
    {
        public readonly int Index;
        public BodyId(int index) { Index = index; }
        public static readonly BodyId World = new BodyId(Native.World);
        public override string ToString() { return "body " + Index; }
    }

    public struct JointId
    {
        public readonly int Index;
        public JointId(int index) { Index = index; }
        public override string ToString() { return "joint " + Index; }
    }

    public struct ValidationMessage
    {
        public int Code, Severity;
        public int Body, Joint;
        public string Text;
    }

    public sealed class Mechanism : IDisposable
    {
        private ulong id;

        static Mechanism()
        {
            KjException.Check(Native.kj_check_abi(Native.AbiVersion));
        }

        public Mechanism()
        {
            KjException.Check(Native.kj_mechanism_create(out id));
        }

        private Mechanism(ulong adopted, string notes)
        {
            id = adopted;
            ImportNotes = notes;
        }

        // ---- files (docs/file-format.md); KjException carries the position of a bad file
        /// <summary>What the importer could not represent yet, one line each; "" if nothing.</summary>
        public string ImportNotes { get; private set; } = "";

        private delegate int Reader(byte[] text, UIntPtr length, out ulong m, byte[] message, UIntPtr capacity);

        private static Mechanism FromText(string text, Reader reader)
        {
            byte[] utf8 = System.Text.Encoding.UTF8.GetBytes(text ?? "");
            byte[] message = new byte[4096];
            ulong adopted;
            KjException.Check(reader(utf8, (UIntPtr)utf8.Length, out adopted, message, (UIntPtr)message.Length));
            return new Mechanism(adopted, Native.FromUtf8Z(message));
        }

        public static Mechanism FromJson(string text) { return FromText(text, Native.kj_mechanism_load_json); }
        public static Mechanism FromUrdf(string text) { return FromText(text, Native.kj_mechanism_import_urdf); }
        public static Mechanism FromSdformat(string text) { return FromText(text, Native.kj_mechanism_import_sdformat); }

        /// <summary>MJCF at qpos0, or placed at the named keyframe.</summary>
        public static Mechanism FromMjcf(string text, string keyframe = null)
        {
            byte[] key = keyframe == null ? null : Native.Utf8Z(keyframe);
            return FromText(text, (byte[] t, UIntPtr n, out ulong m, byte[] msg, UIntPtr c) => Native.kj_mechanism_import_mjcf(t, n, key, out m, msg, c));
        }

        public string ToJson()
        {
            UIntPtr needed;
            Native.kj_mechanism_save_json(Id, null, UIntPtr.Zero, out needed);
            byte[] buffer = new byte[(int)needed];
            KjException.Check(Native.kj_mechanism_save_json(Id, buffer, (UIntPtr)buffer.Length, out needed));
            return Native.FromUtf8Z(buffer);
        }

        /// <summary>The whole variable state (poses, joint values and turns, drives, held limits, targets,
        /// the last report, the motion history, velocities): an editor's undo, a simulation's rewind.</summary>
        public byte[] SaveState()
        {
            UIntPtr needed;
            Native.kj_mechanism_save_state(Id, null, UIntPtr.Zero, out needed);
            byte[] snapshot = new byte[(int)needed];
            KjException.Check(Native.kj_mechanism_save_state(Id, snapshot, (UIntPtr)snapshot.Length, out needed));
            return snapshot;
        }

        /// <summary>Puts a SaveState snapshot back: later solves are bit-identical to a mechanism's that never
        /// left it. Another mechanism's, a cut or a damaged snapshot throws KjException and changes nothing.</summary>
        public void RestoreState(byte[] snapshot)
        {
            if (snapshot == null) throw new ArgumentNullException(nameof(snapshot));
            KjException.Check(Native.kj_mechanism_restore_state(Id, snapshot, (UIntPtr)snapshot.Length));
        }

        public string BodyName(BodyId body) { return Name(body.Index, true); }
        public string JointName(JointId joint) { return Name(joint.Index, false); }

        // The whole sentence (kj_message's text is cut at 255 bytes).
        private string MessageText(int index)
        {
            UIntPtr needed;
            Native.kj_mechanism_get_message_text(Id, index, null, UIntPtr.Zero, out needed);
            byte[] buffer = new byte[Math.Max(1, (int)needed)];
            KjException.Check(Native.kj_mechanism_get_message_text(Id, index, buffer, (UIntPtr)buffer.Length, out needed));
            return Native.FromUtf8Z(buffer);
        }

        private string Name(int index, bool body)
        {
            UIntPtr needed;
            if (body) Native.kj_body_get_name(Id, index, null, UIntPtr.Zero, out needed);
            else Native.kj_joint_get_name(Id, index, null, UIntPtr.Zero, out needed);
            byte[] buffer = new byte[Math.Max(1, (int)needed)];
            KjException.Check(body ? Native.kj_body_get_name(Id, index, buffer, (UIntPtr)buffer.Length, out needed)
                                   : Native.kj_joint_get_name(Id, index, buffer, (UIntPtr)buffer.Length, out needed));
            return Native.FromUtf8Z(buffer);
        }

        /// <summary>Pins a body where it is, such as a floating base held for a projection, or frees it.</summary>
        public void SetBodyFixed(BodyId body, bool fixedInPlace) { KjException.Check(Native.kj_body_set_fixed(Id, body.Index, fixedInPlace ? 1 : 0)); }

        // Released from the finalizer too: the registry tolerates any thread, and an unreachable
        // mechanism is used by none.
        ~Mechanism() { Release(); }

        public void Dispose()
        {
            Release();
            GC.SuppressFinalize(this);
        }

        private void Release()
        {
            if (id != 0) Native.kj_mechanism_destroy(id);
            id = 0;
        }

        public ulong Id
        {
            get
            {
                if (id == 0) throw new ObjectDisposedException("Mechanism");
                return id;
            }
        }

        // ---- building
        public BodyId AddBody(string name, Pose pose, bool isFixed)
        {
            BodyDef def = new BodyDef();
            KjException.Check(Native.kj_body_def_init(ref def, (uint)Marshal.SizeOf(typeof(BodyDef))));
            def.Pose = pose;
            def.Fixed = isFixed ? 1 : 0;
            IntPtr utf8 = AllocUtf8(name);
            try
            {
                def.Name = utf8;
                int body;
                KjException.Check(Native.kj_mechanism_add_body(Id, ref def, out body));
                return new BodyId(body);
            }
            finally { Marshal.FreeHGlobal(utf8); }
        }

        public BodyId AddBody(string name, Vec3 position, bool isFixed = false)
        {
            return AddBody(name, new Pose(position, Quat.Identity), isFixed);
        }

        // Fill the def from JointDefaults() and pass it here; Name goes separately so the caller never handles pointers.
        public JointId AddJoint(string name, JointDef def)
        {
            // StructSize and the cookie stay as JointDefaults() left them: a def made any other way is
            // refused by the library (KJ_ERROR_STRUCT_SIZE) rather than read with zeros for its defaults.
            IntPtr utf8 = AllocUtf8(name);
            try
            {
                def.Name = utf8;
                int joint;
                KjException.Check(Native.kj_mechanism_add_joint(Id, ref def, out joint));
                return new JointId(joint);
            }
            finally { Marshal.FreeHGlobal(utf8); }
        }

        public static JointDef JointDefaults()
        {
            JointDef def = new JointDef();
            KjException.Check(Native.kj_joint_def_init(ref def, (uint)Marshal.SizeOf(typeof(JointDef))));
            return def;
        }

        public JointId AddJoint(string name, int type, BodyId a, BodyId b, Vec3 anchorA, Vec3 anchorB, Vec3 axisA,
                                Vec3 axisB = new Vec3(), double valueAtAssembly = 0)
        {
            JointDef def = JointDefaults();
            def.Type = type;
            def.BodyA = a.Index;
            def.BodyB = b.Index;
            def.AnchorA = anchorA;
            def.AnchorB = anchorB;
            def.AxisA = axisA;
            def.AxisB = axisB;
            def.ValueAtAssembly = valueAtAssembly;
            return AddJoint(name, def);
        }

        // value_b = ratio * value_a + offset, in the joints' units (deg or mm); CouplingType.Gear's ratio is
        // turns of b per turn of a, CouplingType.RackAndPinion's mm of rack per turn of pinion a.
        // coordinateA / coordinateB: a cylindrical or planar joint's coordinate (-1: the joint's value).
        public int AddCoupling(string name, int type, JointId a, JointId b, double ratio = 1, double offset = 0, int coordinateA = -1,
                               int coordinateB = -1)
        {
            CouplingDef def = new CouplingDef();
            KjException.Check(Native.kj_coupling_def_init(ref def, (uint)Marshal.SizeOf(typeof(CouplingDef))));
            def.Type = type;
            def.JointA = a.Index;
            def.JointB = b.Index;
            def.Ratio = ratio;
            def.Offset = offset;
            def.CoordinateA = coordinateA;
            def.CoordinateB = coordinateB;
            IntPtr utf8 = AllocUtf8(name);
            try
            {
                def.Name = utf8;
                int coupling;
                KjException.Check(Native.kj_mechanism_add_coupling(Id, ref def, out coupling));
                return coupling;
            }
            finally { Marshal.FreeHGlobal(utf8); }
        }

        public int CouplingCount
        {
            get
            {
                int count;
                KjException.Check(Native.kj_mechanism_coupling_count(Id, out count));
                return count;
            }
        }

        public BodyId FindBody(string name)
        {
            int body;
            KjException.Check(Native.kj_mechanism_find_body(Id, Native.Utf8Z(name), out body));
            return new BodyId(body);
        }

        public JointId FindJoint(string name)
        {
            int joint;
            KjException.Check(Native.kj_mechanism_find_joint(Id, Native.Utf8Z(name), out joint));
            return new JointId(joint);
        }

        // ---- drives, limits, settings (degrees or mm)
        public void SetDrive(JointId joint, double value) { KjException.Check(Native.kj_joint_set_drive(Id, joint.Index, value)); }
        public void ClearDrive(JointId joint) { KjException.Check(Native.kj_joint_clear_drive(Id, joint.Index)); }

        public void SetDriveValues(int[] joints, double[] values)
        {
            if (joints == null || values == null) throw new ArgumentNullException(joints == null ? "joints" : "values");
            if (joints.Length != values.Length) throw new ArgumentException("joints and values differ in length");
            KjException.Check(Native.kj_mechanism_set_drive_values(Id, joints, values, joints.Length));
        }

        public void SetLimits(JointId joint, bool useLimits, double lower, double upper)
        {
            KjException.Check(Native.kj_joint_set_limits(Id, joint.Index, useLimits ? 1 : 0, lower, upper));
        }

        // ---- per coordinate: a cylindrical joint's 0 angle, 1 slide; a planar joint's 0 x, 1 y, 2 angle
        // (the joint calls above refuse those joints; on others coordinate 0 is the joint's value)
        public int ScalarCoordinateCount(JointId joint)
        {
            int count;
            KjException.Check(Native.kj_joint_scalar_coordinate_count(Id, joint.Index, out count));
            return count;
        }

        public void SetCoordinateDrive(JointId joint, int coordinate, double value)
        {
            KjException.Check(Native.kj_joint_set_coordinate_drive(Id, joint.Index, coordinate, value));
        }

        public void ClearCoordinateDrive(JointId joint, int coordinate)
        {
            KjException.Check(Native.kj_joint_clear_coordinate_drive(Id, joint.Index, coordinate));
        }

        public void SetCoordinateLimits(JointId joint, int coordinate, bool useLimits, double lower, double upper)
        {
            KjException.Check(Native.kj_joint_set_coordinate_limits(Id, joint.Index, coordinate, useLimits ? 1 : 0, lower, upper));
        }

        private static readonly uint CoordinateStateSize = (uint)Marshal.SizeOf(typeof(CoordinateState));

        public CoordinateState GetCoordinateState(JointId joint, int coordinate)
        {
            var state = new CoordinateState { StructSize = CoordinateStateSize };
            KjException.Check(Native.kj_joint_get_coordinate_state(Id, joint.Index, coordinate, ref state));
            return state;
        }

        public SolverSettings Settings
        {
            get
            {
                var s = new SolverSettings { StructSize = (uint)Marshal.SizeOf(typeof(SolverSettings)) };
                KjException.Check(Native.kj_mechanism_get_solver_settings(Id, ref s));
                return s;
            }
            set { KjException.Check(Native.kj_mechanism_set_solver_settings(Id, ref value)); }
        }

        // ---- solving and state
        // "converged", "unreachable", "singular", "failed", "no solve" or "budget spent" for SolveReport.Termination.
        public static string TerminationName(int termination) { return Marshal.PtrToStringAnsi(Native.kj_termination_string(termination)); }

        private static readonly uint SolveReportSize = (uint)Marshal.SizeOf(typeof(SolveReport));

        public SolveReport Solve()
        {
            var report = new SolveReport { StructSize = SolveReportSize };
            KjException.Check(Native.kj_mechanism_solve(Id, ref report));
            return report;
        }

        // Closes the loops from a pose far from closed (an import, a rough first guess) on the branch the
        // limits allow; set the drives first. A one-off call, not for every frame.
        public AssemblyReport Assemble()
        {
            var report = new AssemblyReport { StructSize = (uint)Marshal.SizeOf(typeof(AssemblyReport)) };
            KjException.Check(Native.kj_mechanism_assemble(Id, ref report));
            return report;
        }

        // The same within a budget: starting points per group, iterations per start, multiply-adds in
        // all (DefaultAssemblySettings() holds Assemble's). Out of range: a KjException, nothing changed.
        public AssemblyReport Assemble(AssemblySettings settings)
        {
            var report = new AssemblyReport { StructSize = (uint)Marshal.SizeOf(typeof(AssemblyReport)) };
            KjException.Check(Native.kj_mechanism_assemble_with_settings(Id, ref settings, ref report));
            return report;
        }

        public static AssemblySettings DefaultAssemblySettings()
        {
            var settings = new AssemblySettings();
            KjException.Check(Native.kj_assembly_settings_init(ref settings, (uint)Marshal.SizeOf(typeof(AssemblySettings))));
            return settings;
        }

        public SolveReport LastReport
        {
            get
            {
                var report = new SolveReport { StructSize = SolveReportSize };
                KjException.Check(Native.kj_mechanism_get_solve_report(Id, ref report));
                return report;
            }
        }

        public int BodyCount { get { int n; KjException.Check(Native.kj_mechanism_body_count(Id, out n)); return n; } }
        public int JointCount { get { int n; KjException.Check(Native.kj_mechanism_joint_count(Id, out n)); return n; } }

        public Pose GetPose(BodyId body)
        {
            Pose pose;
            KjException.Check(Native.kj_body_get_pose(Id, body.Index, out pose));
            return pose;
        }

        public void SetPose(BodyId body, Pose pose) { KjException.Check(Native.kj_body_set_pose(Id, body.Index, ref pose)); }

        // Every pose into the caller's array in one call (the blittable array is pinned, not copied per element).
        public int GetBodyPoses(Pose[] poses)
        {
            if (poses == null) throw new ArgumentNullException("poses");
            int count;
            KjException.Check(Native.kj_mechanism_get_body_poses(Id, poses, poses.Length, out count));
            return count;
        }

        private static readonly uint VelocityReportSize = (uint)Marshal.SizeOf(typeof(VelocityReport));

        // The velocities of the solved pose for the active coordinates' rates (deg/s or mm/s, in the
        // order of the active joints); read back with GetVelocity, GetVelocities, GetPointVelocity and
        // GetRate until the mechanism changes.
        public VelocityReport SolveVelocities(double[] driveRates)
        {
            if (driveRates == null) throw new ArgumentNullException("driveRates");
            var report = new VelocityReport { StructSize = VelocityReportSize };
            KjException.Check(Native.kj_mechanism_solve_velocities(Id, driveRates, driveRates.Length, ref report));
            return report;
        }

        public Twist GetVelocity(BodyId body)
        {
            Twist twist;
            KjException.Check(Native.kj_body_get_velocity(Id, body.Index, out twist));
            return twist;
        }

        // Every body's twist into `twists` (at least BodyCount long); returns the count.
        public int GetVelocities(Twist[] twists)
        {
            if (twists == null) throw new ArgumentNullException("twists");
            int count;
            KjException.Check(Native.kj_mechanism_get_body_velocities(Id, twists, twists.Length, out count));
            return count;
        }

        public Vec3 GetPointVelocity(BodyId body, Vec3 localPoint)
        {
            Vec3 velocity;
            KjException.Check(Native.kj_body_get_point_velocity(Id, body.Index, localPoint, out velocity));
            return velocity;
        }

        // The accelerations of the solved pose at the velocities SolveVelocities left, for the active
        // coordinates' accelerations (deg/s^2 or mm/s^2, active-joint order); read back with
        // GetAcceleration, GetAccelerations, GetPointAcceleration and GetJointAcceleration (a Twist's
        // Linear in mm/s^2, Angular in deg/s^2) until the mechanism or its velocities change.
        public VelocityReport SolveAccelerations(double[] driveAccelerations)
        {
            if (driveAccelerations == null) throw new ArgumentNullException("driveAccelerations");
            var report = new VelocityReport { StructSize = VelocityReportSize };
            KjException.Check(Native.kj_mechanism_solve_accelerations(Id, driveAccelerations, driveAccelerations.Length, ref report));
            return report;
        }

        public Twist GetAcceleration(BodyId body)
        {
            Twist acceleration;
            KjException.Check(Native.kj_body_get_acceleration(Id, body.Index, out acceleration));
            return acceleration;
        }

        // Every body's acceleration into `accelerations` (at least BodyCount long); returns the count.
        public int GetAccelerations(Twist[] accelerations)
        {
            if (accelerations == null) throw new ArgumentNullException("accelerations");
            int count;
            KjException.Check(Native.kj_mechanism_get_body_accelerations(Id, accelerations, accelerations.Length, out count));
            return count;
        }

        public Vec3 GetPointAcceleration(BodyId body, Vec3 localPoint)
        {
            Vec3 acceleration;
            KjException.Check(Native.kj_body_get_point_acceleration(Id, body.Index, localPoint, out acceleration));
            return acceleration;
        }

        public double GetJointAcceleration(JointId joint)
        {
            double acceleration;
            KjException.Check(Native.kj_joint_get_acceleration(Id, joint.Index, out acceleration));
            return acceleration;
        }

        public double GetCoordinateAcceleration(JointId joint, int coordinate)
        {
            double acceleration;
            KjException.Check(Native.kj_joint_get_coordinate_acceleration(Id, joint.Index, coordinate, out acceleration));
            return acceleration;
        }

        private static readonly uint SingularityReportSize = (uint)Marshal.SizeOf(typeof(SingularityReport));

        // Both singularity measures at the solved pose: the inverse one for the point (mm, the body's
        // frame), or with withOrientation for the body's pose (docs/motion.md).
        public SingularityReport GetSingularity(BodyId body, Vec3 localPoint, bool withOrientation)
        {
            var report = new SingularityReport { StructSize = SingularityReportSize };
            KjException.Check(Native.kj_mechanism_get_singularity(Id, body.Index, localPoint, withOrientation ? 1 : 0, ref report));
            return report;
        }

        private static readonly uint JointReadoutSize = (uint)Marshal.SizeOf(typeof(JointReadout));

        /// <summary>Every joint at the current pose into `readouts` (at least JointCount long), in joint
        /// order; returns how many.</summary>
        public int GetJointReadouts(JointReadout[] readouts)
        {
            if (readouts == null) throw new ArgumentNullException(nameof(readouts));
            if (readouts.Length > 0) readouts[0].StructSize = JointReadoutSize;
            int count;
            KjException.Check(Native.kj_mechanism_get_joint_readouts(Id, readouts, readouts.Length, out count));
            return count;
        }

        /// <summary>What to draw of the mechanism at its pose, into the caller's arrays (any may be null to
        /// leave that kind out); the counts say how many there are. Arrays too short throw KjException
        /// (capacity) with nothing written: call with nulls first to size them.</summary>
        public void DebugDraw(int flags, double symbolMm, DrawSegment[] segments, DrawPoint[] points, DrawLabel[] labels,
                              out int segmentCount, out int pointCount, out int labelCount)
        {
            KjException.Check(Native.kj_mechanism_debug_draw(Id, flags, symbolMm, segments, segments == null ? 0 : segments.Length, out segmentCount,
                                                             points, points == null ? 0 : points.Length, out pointCount, labels,
                                                             labels == null ? 0 : labels.Length, out labelCount));
        }

        /// <summary>A debug-draw label's text.</summary>
        public static string LabelText(DrawLabel[] labels, int index)
        {
            if (labels == null) throw new ArgumentNullException(nameof(labels));
            if (index < 0 || index >= labels.Length) throw new ArgumentOutOfRangeException(nameof(index));
            GCHandle pinned = GCHandle.Alloc(labels, GCHandleType.Pinned);
            try
            {
                IntPtr text = Marshal.UnsafeAddrOfPinnedArrayElement(labels, index) + (int)Marshal.OffsetOf(typeof(DrawLabel), "Text0");
                return Marshal.PtrToStringAnsi(text);
            }
            finally { pinned.Free(); }
        }

        // The drive Jacobian, row-major into `jacobian`: per active coordinate (a column), the body's
        // velocity for a unit rate of it alone, 6 rows (origin mm/s, angular deg/s); returns the columns.
        public int GetDriveJacobian(BodyId body, double[] jacobian)
        {
            if (jacobian == null) throw new ArgumentNullException("jacobian");
            int columns;
            KjException.Check(Native.kj_mechanism_get_body_jacobian(Id, body.Index, jacobian, jacobian.Length, out columns));
            return columns;
        }

        // The same for a point (mm, the body's frame): 3 rows of its velocity.
        public int GetPointJacobian(BodyId body, Vec3 localPoint, double[] jacobian)
        {
            if (jacobian == null) throw new ArgumentNullException("jacobian");
            int columns;
            KjException.Check(Native.kj_mechanism_get_point_jacobian(Id, body.Index, localPoint, jacobian, jacobian.Length, out columns));
            return columns;
        }

        // The active coordinates' rates that give the point the world velocity (mm/s) into `rates`;
        // false where none do (then the least-squares rates).
        public bool DriveRatesForPointVelocity(BodyId body, Vec3 localPoint, Vec3 velocity, double[] rates)
        {
            if (rates == null) throw new ArgumentNullException("rates");
            int reachable;
            KjException.Check(Native.kj_mechanism_drive_rates_for_point_velocity(Id, body.Index, localPoint, velocity, rates, rates.Length, out reachable));
            return reachable != 0;
        }

        public double GetRate(JointId joint)
        {
            double rate;
            KjException.Check(Native.kj_joint_get_rate(Id, joint.Index, out rate));
            return rate;
        }

        public double GetCoordinateRate(JointId joint, int coordinate)
        {
            double rate;
            KjException.Check(Native.kj_joint_get_coordinate_rate(Id, joint.Index, coordinate, out rate));
            return rate;
        }

        public double GetValue(JointId joint)
        {
            double value;
            KjException.Check(Native.kj_joint_get_value(Id, joint.Index, out value));
            return value;
        }

        public int GetJointValues(double[] values)
        {
            if (values == null) throw new ArgumentNullException("values");
            int count;
            KjException.Check(Native.kj_mechanism_get_joint_values(Id, values, values.Length, out count));
            return count;
        }

        public JointState GetState(JointId joint)
        {
            var state = new JointState { StructSize = (uint)Marshal.SizeOf(typeof(JointState)) };
            KjException.Check(Native.kj_joint_get_state(Id, joint.Index, ref state));
            return state;
        }

        // ---- validation
        public ValidationReport Validate(out ValidationMessage[] messages)
        {
            var report = new ValidationReport { StructSize = (uint)Marshal.SizeOf(typeof(ValidationReport)) };
            int status = Native.kj_mechanism_validate(Id, ref report);
            if (status != Status.Validation) KjException.Check(status);  // configuration errors are in the report
            messages = new ValidationMessage[report.MessageCount];
            IntPtr buffer = Marshal.AllocHGlobal(Marshal.SizeOf(typeof(NativeMessage)));
            try
            {
                for (int i = 0; i < report.MessageCount; ++i)
                {
                    KjException.Check(Native.kj_mechanism_get_message(Id, i, buffer));
                    NativeMessage m = (NativeMessage)Marshal.PtrToStructure(buffer, typeof(NativeMessage));
                    messages[i] = new ValidationMessage { Code = m.Code, Severity = m.Severity, Body = m.Body, Joint = m.Joint, Text = MessageText(i) };
                }
            }
            finally { Marshal.FreeHGlobal(buffer); }
            return report;
        }

        // ---- inverse mode
        public int[] ActiveJoints()
        {
            int count;
            KjException.Check(Native.kj_mechanism_active_joint_count(Id, out count));
            int[] joints = new int[count];
            KjException.Check(Native.kj_mechanism_get_active_joints(Id, joints, count, out count));
            return joints;
        }

        // Each ActiveJoints entry's coordinate (a joint driven on two coordinates is listed twice).
        public int[] ActiveCoordinates()
        {
            int count;
            KjException.Check(Native.kj_mechanism_active_joint_count(Id, out count));
            int[] coordinates = new int[count];
            KjException.Check(Native.kj_mechanism_get_active_coordinates(Id, coordinates, count, out count));
            return coordinates;
        }

        public bool SolveInverse(BodyId link, Vec3 localPoint, Vec3 worldTarget, double[] values)
        {
            if (values == null) throw new ArgumentNullException("values");
            int reachable;
            KjException.Check(Native.kj_mechanism_solve_inverse(Id, link.Index, localPoint, worldTarget, values, values.Length, out reachable));
            return reachable != 0;
        }

        public bool DriveToPosition(BodyId link, Vec3 localPoint, Vec3 worldTarget)
        {
            int reachable;
            KjException.Check(Native.kj_mechanism_drive_to_position(Id, link.Index, localPoint, worldTarget, out reachable));
            return reachable != 0;
        }

        public void SetTarget(BodyId link, Vec3 localPoint, Vec3 worldTarget)
        {
            KjException.Check(Native.kj_mechanism_set_target(Id, link.Index, localPoint, worldTarget));
        }

        public void SetTargetPose(BodyId link, Vec3 localPoint, Pose worldPose)
        {
            KjException.Check(Native.kj_mechanism_set_target_pose(Id, link.Index, localPoint, ref worldPose));
        }

        public void ClearTarget(BodyId link) { KjException.Check(Native.kj_mechanism_clear_target(Id, link.Index)); }

        // One kj_solve_batch over the library's worker pool (threads = 0: all cores); bit-identical to
        // solving each alone. `ids` is the caller's scratch array (reused per frame: no garbage).
        public static void SolveBatch(IList<Mechanism> mechanisms, ulong[] ids, int threads, SolveReport[] reports)
        {
            if (mechanisms == null || ids == null) throw new ArgumentNullException(mechanisms == null ? "mechanisms" : "ids");
            if (ids.Length < mechanisms.Count || (reports != null && reports.Length < mechanisms.Count))
            {
                throw new ArgumentException("ids and reports need room for every mechanism");
            }
            for (int i = 0; i < mechanisms.Count; ++i) ids[i] = mechanisms[i].Id;
            if (reports != null && reports.Length > 0) reports[0].StructSize = SolveReportSize;  // the array's stride
            KjException.Check(Native.kj_solve_batch(ids, mechanisms.Count, threads, reports));
        }

        // Joins the library's worker threads (before an engine unloads the plugin).
        public static void Shutdown() { KjException.Check(Native.kj_shutdown()); }

        private static IntPtr AllocUtf8(string text)
        {
            if (string.IsNullOrEmpty(text)) return IntPtr.Zero;
            byte[] bytes = Native.Utf8Z(text);
            IntPtr p = Marshal.AllocHGlobal(bytes.Length);
            Marshal.Copy(bytes, 0, p, bytes.Length);
            return p;
        }
    }
}
