// The library's joint table, read once through kj_joint_type_get_info: how many coordinates each
// type has, which of them take drives, which is its value and in which unit. The binding and the
// Unity layer ask here instead of keeping rules of their own.
using System.Runtime.InteropServices;

namespace KinematicJoints
{
    public static class JointTypes
    {
        private static JointTypeInfo[] table;

        public static JointTypeInfo Info(int type)
        {
            JointTypeInfo[] known = table ?? (table = ReadTable());
            if (type >= 0 && type < known.Length) return known[type];
            var info = new JointTypeInfo { StructSize = (uint)Marshal.SizeOf(typeof(JointTypeInfo)) };
            KjException.Check(Native.kj_joint_type_get_info(type, ref info));  // raises with the library's message
            return info;
        }

        public static string Name(int type) { return Marshal.PtrToStringAnsi(Info(type).Name); }
        // The type has more than one coordinate that takes drives and limits (cylindrical, planar).
        public static bool HasSeveralScalarCoordinates(int type) { return Info(type).ScalarCoordinateCount > 1; }
        public static int ValueCoordinate(int type) { return Info(type).ValueCoordinate; }
        public static bool CoordinateIsLength(int type, int coordinate) { return Info(type).CoordinateUnit(coordinate) == Unit.Mm; }
        public static bool ValueIsLength(int type) { return Info(type).ValueUnit == Unit.Mm; }

        private static JointTypeInfo[] ReadTable()
        {
            var infos = new JointTypeInfo[JointType.Count];
            for (int type = 0; type < infos.Length; ++type)
            {
                infos[type] = new JointTypeInfo { StructSize = (uint)Marshal.SizeOf(typeof(JointTypeInfo)) };
                KjException.Check(Native.kj_joint_type_get_info(type, ref infos[type]));
            }
            return infos;
        }
    }
}
