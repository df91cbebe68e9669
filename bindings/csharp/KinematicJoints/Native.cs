// P/Invoke declarations matching include/kinematic_joints/kj.h exactly: cdecl, blittable structs with
// explicit layout, int for the C booleans. The layout test checks every offset against the C compiler.
using System;
using System.Runtime.InteropServices;

namespace KinematicJoints
{
    [StructLayout(LayoutKind.Explicit, Size = 24)]
    public struct Vec3
    {
        [FieldOffset(0)] public double X;
        [FieldOffset(8)] public double Y;
        [FieldOffset(16)] public double Z;
        public Vec3(double x, double y, double z) { X = x; Y = y; Z = z; }
        public override string ToString() { return "(" + X + ", " + Y + ", " + Z + ")"; }
    }

    [StructLayout(LayoutKind.Explicit, Size = 32)]
    public struct Quat
    {
        [FieldOffset(0)] public double X;
        [FieldOffset(8)] public double Y;
        [FieldOffset(16)] public double Z;
        [FieldOffset(24)] public double W;
        public Quat(double x, double y, double z, double w) { X = x; Y = y; Z = z; W = w; }
        public static Quat Identity { get { return new Quat(0, 0, 0, 1); } }
    }

    // One scalar coordinate of a joint (kj_coordinate_state, since ABI 3): deg or mm.
    [StructLayout(LayoutKind.Explicit, Size = 64)]
    public struct CoordinateState
    {
        [FieldOffset(0)] public uint StructSize;
        [FieldOffset(4)] public int IsAngle;
        [FieldOffset(8)] public int Driven;
        [FieldOffset(12)] public int DriveClamped;
        [FieldOffset(16)] public int LimitActive;
        [FieldOffset(20)] public int UseLimits;
        [FieldOffset(24)] public double Value;
        [FieldOffset(32)] public double DriveRequest;
        [FieldOffset(40)] public double DriveTarget;
        [FieldOffset(48)] public double LowerLimit;
        [FieldOffset(56)] public double UpperLimit;
    }

    [StructLayout(LayoutKind.Explicit, Size = 56)]
    public struct Pose
    {
        [FieldOffset(0)] public Vec3 Position;   // mm
        [FieldOffset(24)] public Quat Rotation;  // unit quaternion, body to world
        public Pose(Vec3 position, Quat rotation) { Position = position; Rotation = rotation; }
    }

    [StructLayout(LayoutKind.Explicit, Size = 80)]
    public struct BodyDef
    {
        [FieldOffset(0)] public uint StructSize;
        [FieldOffset(4)] public uint InternalCookie;
        [FieldOffset(8)] public IntPtr Name;  // UTF-8, owned by the caller for the call
        [FieldOffset(16)] public Pose Pose;
        [FieldOffset(72)] public int Fixed;
        [FieldOffset(76)] public int Reserved;
    }

    [StructLayout(LayoutKind.Explicit, Size = 168)]
    public struct JointDef
    {
        [FieldOffset(0)] public uint StructSize;
        [FieldOffset(4)] public uint InternalCookie;
        [FieldOffset(8)] public IntPtr Name;
        [FieldOffset(16)] public int Type;
        [FieldOffset(20)] public int BodyA;
        [FieldOffset(24)] public int BodyB;
        [FieldOffset(28)] public int UseLimits;
        [FieldOffset(32)] public Vec3 AnchorA;
        [FieldOffset(56)] public Vec3 AnchorB;
        [FieldOffset(80)] public Vec3 AxisA;
        [FieldOffset(104)] public Vec3 AxisB;
        [FieldOffset(128)] public double LowerLimit;
        [FieldOffset(136)] public double UpperLimit;
        [FieldOffset(144)] public double ValueAtAssembly;
        [FieldOffset(152)] public double Lead;      // screw: mm of slide per turn, signed
        [FieldOffset(160)] public double Distance;  // distance joint: rod length in mm, 0 = as assembled
    }

    [StructLayout(LayoutKind.Explicit, Size = 56)]
    public struct CouplingDef
    {
        [FieldOffset(0)] public uint StructSize;
        [FieldOffset(4)] public uint InternalCookie;
        [FieldOffset(8)] public IntPtr Name;
        [FieldOffset(16)] public int Type;
        [FieldOffset(20)] public int JointA;
        [FieldOffset(24)] public int JointB;
        [FieldOffset(28)] public int Reserved;
        [FieldOffset(32)] public double Ratio;
        [FieldOffset(40)] public double Offset;
        [FieldOffset(48)] public int CoordinateA;  // -1 (default): joint A's value; else its coordinate
        [FieldOffset(52)] public int CoordinateB;
    }

    [StructLayout(LayoutKind.Explicit, Size = 64)]
    public struct SolverSettings
    {
        [FieldOffset(0)] public uint StructSize;
        [FieldOffset(4)] public uint InternalCookie;
        [FieldOffset(8)] public int MaxIterations;
        [FieldOffset(12)] public int MaxSubsteps;
        [FieldOffset(16)] public double Damping;
        [FieldOffset(24)] public double ToleranceMm;
        [FieldOffset(32)] public double LengthScaleMm;
        [FieldOffset(40)] public double MaxDriveStepDeg;
        [FieldOffset(48)] public double MaxDriveStepMm;
        [FieldOffset(56)] public int UseDenseBackend;
        [FieldOffset(60)] public int LinearBackend; // KJ_LINEAR_BACKEND_*
    }

    [StructLayout(LayoutKind.Explicit, Size = 136)]
    public struct SolveReport
    {
        [FieldOffset(0)] public uint StructSize;
        [FieldOffset(4)] public int Converged;
        [FieldOffset(8)] public int Termination;
        [FieldOffset(12)] public int Iterations;
        [FieldOffset(16)] public int Factorizations;
        [FieldOffset(20)] public int Substeps;
        [FieldOffset(24)] public int ActiveLimitCount;
        [FieldOffset(28)] public int ClampedDriveCount;
        [FieldOffset(32)] public int WorstJoint;
        [FieldOffset(36)] public int Reserved;
        [FieldOffset(40)] public double ResidualMm;
        [FieldOffset(48)] public double StructuralResidualMm;
        [FieldOffset(56)] public double DriveResidualMm;
        [FieldOffset(64)] public double SolveTimeMs;
        [FieldOffset(72)] public double SingularityMeasure;
        [FieldOffset(80)] public int Reachable;
        [FieldOffset(84)] public int TargetCount;
        [FieldOffset(88)] public double TargetDistanceMm;
        // The residuals apart by unit (ABI 2 on; StructSize says whether they were written).
        [FieldOffset(96)] public double StructuralPositionMm;
        [FieldOffset(104)] public double StructuralAngleDeg;
        [FieldOffset(112)] public double DrivePositionMm;
        [FieldOffset(120)] public double DriveAngleDeg;
        // The constraint singularity's estimate (ABI 3 on): the smallest singular value of the rows'
        // Jacobian, 0 at a singular pose, -1 where the solve made no factorization of them.
        [FieldOffset(128)] public double ConstraintSingularity;
        public bool IsConverged { get { return Converged != 0; } }
        public bool IsReachable { get { return Reachable != 0; } }
    }

    // A body's velocity: its origin's (mm/s) and its angular velocity (deg/s), world frame.
    [StructLayout(LayoutKind.Explicit, Size = 48)]
    public struct Twist
    {
        [FieldOffset(0)] public Vec3 Linear;
        [FieldOffset(24)] public Vec3 Angular;
    }

    [StructLayout(LayoutKind.Explicit, Size = 32)]
    public struct VelocityReport
    {
        [FieldOffset(0)] public uint StructSize;
        [FieldOffset(4)] public int Met;
        [FieldOffset(8)] public int LimitedCount;
        [FieldOffset(12)] public int Refinements;
        [FieldOffset(16)] public int Factorized;
        [FieldOffset(20)] public int Reserved;
        [FieldOffset(24)] public double Residual;
        public bool IsMet { get { return Met != 0; } }
    }

    // How near the solved pose is to a singularity (kj_mechanism_get_singularity, docs/motion.md): the
    // two measures (0 at a singular pose) and the first 8 joints, bodies and active coordinates
    // (indices in GetActiveJoints order) taking part in each, largest first; the counts say how many.
    [StructLayout(LayoutKind.Sequential)]
    public struct SingularityReport
    {
        public uint StructSize;
        public int Factorized;
        public double ConstraintMeasure;
        public double InverseMeasure;
        public int ConstraintJointCount;
        public int ConstraintBodyCount;
        public int InverseDriveCount;
        public int Reserved;
        [MarshalAs(UnmanagedType.ByValArray, SizeConst = 8)] public int[] ConstraintJoints;
        [MarshalAs(UnmanagedType.ByValArray, SizeConst = 8)] public int[] ConstraintBodies;
        [MarshalAs(UnmanagedType.ByValArray, SizeConst = 8)] public int[] InverseDrives;
    }

    // One joint at the current pose, world frame (kj_mechanism_get_joint_readouts, docs/editor.md):
    // anchors in mm, unit axes, its own residual, its coordinates, and per scalar coordinate k its
    // value, limits, distances to them (infinity without limits) and flags (the constants below).
    // Blittable (the arrays as numbered fields), so that reading a scene's joints makes no garbage.
    [StructLayout(LayoutKind.Sequential)]
    public struct JointReadout
    {
        public const int Limited = 1, Driven = 2, Clamped = 4, Held = 8;
        public uint StructSize;
        public int Type;
        public int CoordinateCount;
        public int ScalarCount;
        public int ScalarFlags0, ScalarFlags1, ScalarFlags2;
        public int Open;
        public Vec3 AnchorA;
        public Vec3 AnchorB;
        public Vec3 AxisA;
        public Vec3 AxisB;
        public double ResidualMm;
        public double ResidualDeg;
        public double AxesAngleDeg;
        public double Coordinate0, Coordinate1, Coordinate2, Coordinate3, Coordinate4;
        public double ScalarValue0, ScalarValue1, ScalarValue2;
        public double LowerLimit0, LowerLimit1, LowerLimit2;
        public double UpperLimit0, UpperLimit1, UpperLimit2;
        public double ToLower0, ToLower1, ToLower2;
        public double ToUpper0, ToUpper1, ToUpper2;

        public int Flags(int k) { return k == 0 ? ScalarFlags0 : k == 1 ? ScalarFlags1 : ScalarFlags2; }
        public double Value(int k) { return k == 0 ? ScalarValue0 : k == 1 ? ScalarValue1 : ScalarValue2; }
        public double ToLower(int k) { return k == 0 ? ToLower0 : k == 1 ? ToLower1 : ToLower2; }
        public double ToUpper(int k) { return k == 0 ? ToUpper0 : k == 1 ? ToUpper1 : ToUpper2; }
    }

    // Debug-draw data (kj_mechanism_debug_draw, docs/editor.md): world mm; Kind says what it depicts,
    // Style how it stands (the constants below), Joint and Body which (-1: none).
    public static class Draw
    {
        public const int Axis = 1, Symbol = 2, Limit = 3, Connector = 4, Gap = 5, Target = 6, TargetLine = 7, Anchor = 8, Value = 9;
        public const int BodyA = 1, BodyB = 2, NearLimit = 4, Open = 8, Unreachable = 16, Driven = 32;
        public const int NoConnectors = 1, NoLabels = 2;
        public const int LabelBytes = 32;
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct DrawSegment
    {
        public Vec3 From;
        public Vec3 To;
        public int Kind, Style, Joint, Body;
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct DrawPoint
    {
        public Vec3 At;
        public int Kind, Style, Joint, Body;
    }

    // The text is a fixed 32-byte NUL-terminated buffer after the fields: Mechanism.LabelText reads it.
    [StructLayout(LayoutKind.Explicit, Size = 72)]
    public struct DrawLabel
    {
        [FieldOffset(0)] public Vec3 At;
        [FieldOffset(24)] public int Kind;
        [FieldOffset(28)] public int Style;
        [FieldOffset(32)] public int Joint;
        [FieldOffset(36)] public int Body;
        [FieldOffset(40)] public byte Text0;  // first of Draw.LabelBytes bytes
    }

    [StructLayout(LayoutKind.Explicit, Size = 40)]
    public struct AssemblyReport
    {
        [FieldOffset(0)] public uint StructSize;
        [FieldOffset(4)] public int Closed;
        [FieldOffset(8)] public int GroupCount;
        [FieldOffset(12)] public int OpenGroupCount;
        [FieldOffset(16)] public int Starts;
        [FieldOffset(20)] public int Iterations;
        [FieldOffset(24)] public int UnsearchedGroupCount;
        [FieldOffset(28)] public int Reserved;
        [FieldOffset(32)] public double ResidualMm;
        public bool IsClosed { get { return Closed != 0; } }
    }

    // The search's budget of kj_mechanism_assemble_with_settings; prepared by kj_assembly_settings_init.
    [StructLayout(LayoutKind.Explicit, Size = 24)]
    public struct AssemblySettings
    {
        [FieldOffset(0)] public uint StructSize;
        [FieldOffset(4)] public uint InternalCookie;
        [FieldOffset(8)] public int MaxStarts;
        [FieldOffset(12)] public int MaxIterations;
        [FieldOffset(16)] public double WorkBudget;
    }

    [StructLayout(LayoutKind.Explicit, Size = 72)]
    public struct JointState
    {
        [FieldOffset(0)] public uint StructSize;
        [FieldOffset(4)] public int Type;
        [FieldOffset(8)] public int Driven;
        [FieldOffset(12)] public int DriveClamped;
        [FieldOffset(16)] public int LimitActive;
        [FieldOffset(20)] public int CoordinateCount;
        [FieldOffset(24)] public double Value;
        [FieldOffset(32)] public double DriveRequest;
        [FieldOffset(40)] public double DriveTarget;
        [FieldOffset(48)] public double Coordinate0;
        [FieldOffset(56)] public double Coordinate1;
        [FieldOffset(64)] public double Coordinate2;
    }

    [StructLayout(LayoutKind.Explicit, Size = 56)]
    public struct ValidationReport
    {
        [FieldOffset(0)] public uint StructSize;
        [FieldOffset(4)] public int BodyCount;
        [FieldOffset(8)] public int MovingBodyCount;
        [FieldOffset(12)] public int JointCount;
        [FieldOffset(16)] public int DriveCount;
        [FieldOffset(20)] public int LoopCount;
        [FieldOffset(24)] public int GrublerDof;
        [FieldOffset(28)] public int Mobility;
        [FieldOffset(32)] public int RedundantConstraints;
        [FieldOffset(36)] public int UndrivenDof;
        [FieldOffset(40)] public int MessageCount;
        [FieldOffset(44)] public int ErrorCount;
        [FieldOffset(48)] public int WarningCount;
        [FieldOffset(52)] public int Reserved;
    }

    // The text is read from a fixed 256-byte buffer after the call (see Native.MessageText).
    [StructLayout(LayoutKind.Explicit, Size = 280)]
    public struct NativeMessage
    {
        [FieldOffset(0)] public uint StructSize;
        [FieldOffset(4)] public int Code;
        [FieldOffset(8)] public int Severity;
        [FieldOffset(12)] public int Body;
        [FieldOffset(16)] public int Joint;
        [FieldOffset(20)] public int Reserved;
        [FieldOffset(24)] public byte Text0;  // first of KJ_MESSAGE_TEXT_CAPACITY bytes
    }

    public static class JointType
    {
        public const int Revolute = 0, Prismatic = 1, Spherical = 2, Universal = 3, Cylindrical = 4, Planar = 5, Screw = 6,
            PointOnLine = 7, PointInPlane = 8, Distance = 9;
        public const int Count = 10;
    }

    public static class Unit
    {
        public const int Deg = 0, Mm = 1;
    }

    public static class AxisUse
    {
        public const int Unused = 0, Optional = 1, Required = 2;
    }

    // A joint type as the library's joint table has it (kj_joint_type_get_info); 64-bit layout.
    [StructLayout(LayoutKind.Explicit, Size = 120)]
    public struct JointTypeInfo
    {
        [FieldOffset(0)] public uint StructSize;
        [FieldOffset(4)] public int Type;
        [FieldOffset(8)] public IntPtr Name;
        [FieldOffset(16)] public int StructuralRows;
        [FieldOffset(20)] public int CoordinateCount;
        [FieldOffset(24)] public int ScalarCoordinateCount;
        [FieldOffset(28)] public int ValueCoordinate;
        [FieldOffset(32)] public int ValueUnit;
        [FieldOffset(36)] public int ValueWraps;
        [FieldOffset(40)] public int AxisAUse;
        [FieldOffset(44)] public int AxisBUse;
        [FieldOffset(48)] public int AxesPerpendicular;
        [FieldOffset(52)] public int Reserved;
        [FieldOffset(56)] public IntPtr CoordinateName0;
        [FieldOffset(64)] public IntPtr CoordinateName1;
        [FieldOffset(72)] public IntPtr CoordinateName2;
        [FieldOffset(80)] public IntPtr CoordinateName3;
        [FieldOffset(88)] public IntPtr CoordinateName4;
        [FieldOffset(96)] public int CoordinateUnit0;
        [FieldOffset(100)] public int CoordinateUnit1;
        [FieldOffset(104)] public int CoordinateUnit2;
        [FieldOffset(108)] public int CoordinateUnit3;
        [FieldOffset(112)] public int CoordinateUnit4;
        [FieldOffset(116)] public int Reserved2;

        public int CoordinateUnit(int coordinate)
        {
            switch (coordinate)
            {
                case 0: return CoordinateUnit0;
                case 1: return CoordinateUnit1;
                case 2: return CoordinateUnit2;
                case 3: return CoordinateUnit3;
                case 4: return CoordinateUnit4;
                default: return -1;
            }
        }
    }

    public static class CouplingType
    {
        public const int Linear = 0, Gear = 1, RackAndPinion = 2;
    }

    public static class MessageSeverity
    {
        public const int Info = 0, Warning = 1, Error = 2;
    }

    public static class Status
    {
        public const int Ok = 0, InvalidArgument = 1, NullPointer = 2, InvalidHandle = 3, OutOfRange = 4, NotFound = 5,
            DuplicateName = 6, Capacity = 7, StructSize = 8, InvalidState = 9, Numeric = 10, OutOfMemory = 11, AbiMismatch = 12,
            Internal = 13, Parse = 14, Validation = 15;
    }

    public static class Native
    {
        public const string Library = "kinematic_joints";
        public const int AbiVersion = 4;
        public const int VersionNumber = 100;
        public const int World = -1;
        public const int MessageTextCapacity = 256;

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_version_number();
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern IntPtr kj_version_string();
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_check_abi(int headerAbiVersion);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern IntPtr kj_termination_string(int termination);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern IntPtr kj_status_string(int status);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern IntPtr kj_last_error_message();
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_create(out ulong mechanism);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_destroy(ulong mechanism);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_body_def_init(ref BodyDef def, uint size);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_add_body(ulong m, ref BodyDef def, out int body);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_find_body(ulong m, byte[] utf8Name, out int body);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_def_init(ref JointDef def, uint size);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_add_joint(ulong m, ref JointDef def, out int joint);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_find_joint(ulong m, byte[] utf8Name, out int joint);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_coupling_def_init(ref CouplingDef def, uint size);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_add_coupling(ulong m, ref CouplingDef def, out int coupling);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_coupling_count(ulong m, out int count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_set_drive(ulong m, int joint, double value);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_clear_drive(ulong m, int joint);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_set_drive_values(ulong m, int[] joints, double[] values, int count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_set_limits(ulong m, int joint, int useLimits, double lower, double upper);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_scalar_coordinate_count(ulong m, int joint, out int count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_set_coordinate_drive(ulong m, int joint, int coordinate, double value);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_clear_coordinate_drive(ulong m, int joint, int coordinate);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_set_coordinate_limits(ulong m, int joint, int coordinate, int useLimits, double lower, double upper);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_get_coordinate_state(ulong m, int joint, int coordinate, ref CoordinateState state);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_get_active_coordinates(ulong m, [Out] int[] coordinates, int capacity, out int count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_solver_settings_init(ref SolverSettings settings, uint size);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_set_solver_settings(ulong m, ref SolverSettings settings);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_get_solver_settings(ulong m, ref SolverSettings settings);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_solve(ulong m, ref SolveReport report);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_get_solve_report(ulong m, ref SolveReport report);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_assemble(ulong m, ref AssemblyReport report);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_assembly_settings_init(ref AssemblySettings settings, uint size);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_assemble_with_settings(ulong m, ref AssemblySettings settings, ref AssemblyReport report);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_body_count(ulong m, out int count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_joint_count(ulong m, out int count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_body_get_pose(ulong m, int body, out Pose pose);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_body_set_pose(ulong m, int body, ref Pose pose);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_get_body_poses(ulong m, [Out] Pose[] poses, int capacity, out int count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_get_value(ulong m, int joint, out double value);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_solve_velocities(ulong m, double[] rates, int count, ref VelocityReport report);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_body_get_velocity(ulong m, int body, out Twist twist);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_get_body_velocities(ulong m, [Out] Twist[] twists, int capacity, out int count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_body_get_point_velocity(ulong m, int body, Vec3 localPoint, out Vec3 velocity);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_get_rate(ulong m, int joint, out double rate);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_get_coordinate_rate(ulong m, int joint, int coordinate, out double rate);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_solve_accelerations(ulong m, double[] accelerations, int count, ref VelocityReport report);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_body_get_acceleration(ulong m, int body, out Twist acceleration);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_get_body_accelerations(ulong m, [Out] Twist[] accelerations, int capacity, out int count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_body_get_point_acceleration(ulong m, int body, Vec3 localPoint, out Vec3 acceleration);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_get_acceleration(ulong m, int joint, out double acceleration);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_get_coordinate_acceleration(ulong m, int joint, int coordinate, out double acceleration);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_debug_draw(ulong m, int flags, double symbolMm,
            [Out] DrawSegment[] segments, int segmentCapacity, out int segmentCount, [Out] DrawPoint[] points, int pointCapacity, out int pointCount,
            [Out] DrawLabel[] labels, int labelCapacity, out int labelCount);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_get_joint_readouts(ulong m, [In, Out] JointReadout[] readouts, int capacity, out int count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_get_singularity(ulong m, int body, Vec3 localPoint, int withOrientation, ref SingularityReport report);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_get_body_jacobian(ulong m, int body, [Out] double[] jacobian, int capacity, out int columns);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_get_point_jacobian(ulong m, int body, Vec3 localPoint, [Out] double[] jacobian, int capacity, out int columns);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_drive_rates_for_point_velocity(ulong m, int body, Vec3 localPoint, Vec3 velocity, [Out] double[] rates, int capacity, out int reachable);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_type_get_info(int type, ref JointTypeInfo info);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_get_coordinates(ulong m, int joint, [Out] double[] values, int capacity, out int count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_get_joint_values(ulong m, [Out] double[] values, int capacity, out int count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_get_state(ulong m, int joint, ref JointState state);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_validate(ulong m, ref ValidationReport report);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_get_message(ulong m, int index, IntPtr message);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_active_joint_count(ulong m, out int count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_get_active_joints(ulong m, [Out] int[] joints, int capacity, out int count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_solve_inverse(ulong m, int link, Vec3 localPoint, Vec3 worldTarget, [Out] double[] values, int capacity, out int reachable);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_drive_to_position(ulong m, int link, Vec3 localPoint, Vec3 worldTarget, out int reachable);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_set_target(ulong m, int link, Vec3 localPoint, Vec3 worldTarget);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_set_target_pose(ulong m, int link, Vec3 localPoint, ref Pose worldPose);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_clear_target(ulong m, int link);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_solve_batch(ulong[] mechanisms, int count, int threads, [In, Out] SolveReport[] reports);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_shutdown();
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_body_get_name(ulong m, int body, byte[] buffer, UIntPtr capacity, out UIntPtr needed);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_joint_get_name(ulong m, int joint, byte[] buffer, UIntPtr capacity, out UIntPtr needed);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_get_message_text(ulong m, int index, byte[] buffer, UIntPtr capacity, out UIntPtr needed);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_body_set_fixed(ulong m, int body, int fixedInPlace);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_load_json(byte[] text, UIntPtr length, out ulong m, byte[] message, UIntPtr capacity);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_save_json(ulong m, byte[] buffer, UIntPtr capacity, out UIntPtr needed);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_save_state(ulong m, byte[] buffer, UIntPtr capacity, out UIntPtr needed);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_restore_state(ulong m, byte[] buffer, UIntPtr size);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_import_mjcf(byte[] text, UIntPtr length, byte[] keyframe, out ulong m, byte[] message, UIntPtr capacity);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_import_urdf(byte[] text, UIntPtr length, out ulong m, byte[] message, UIntPtr capacity);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)] public static extern int kj_mechanism_import_sdformat(byte[] text, UIntPtr length, out ulong m, byte[] message, UIntPtr capacity);

        // UTF-8 text from a NUL-terminated library string (static or thread-local, never freed here).
        public static string Utf8(IntPtr text)
        {
            if (text == IntPtr.Zero) return "";
            int length = 0;
            while (Marshal.ReadByte(text, length) != 0) ++length;
            byte[] bytes = new byte[length];
            Marshal.Copy(text, bytes, 0, length);
            return System.Text.Encoding.UTF8.GetString(bytes);
        }

        // The text of a NUL-terminated UTF-8 buffer the library filled.
        public static string FromUtf8Z(byte[] buffer)
        {
            int length = Array.IndexOf(buffer, (byte)0);
            return System.Text.Encoding.UTF8.GetString(buffer, 0, length < 0 ? buffer.Length : length);
        }

        public static byte[] Utf8Z(string text)
        {
            byte[] bytes = System.Text.Encoding.UTF8.GetBytes(text ?? "");
            byte[] z = new byte[bytes.Length + 1];
            Array.Copy(bytes, z, bytes.Length);
            return z;
        }

        public static string LastError() { return Utf8(kj_last_error_message()); }
    }
}
