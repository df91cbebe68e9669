// The library's default solver settings, read once through kj_solver_settings_init.
using System.Runtime.InteropServices;

namespace KinematicJoints
{
    // The library's default solver settings (kj_solver_settings_init), read once: for components and
    // tools whose fields start at the library's defaults.
    public static class SolverDefaults
    {
        private static SolverSettings? settings;

        public static SolverSettings Settings
        {
            get
            {
                if (settings == null)
                {
                    var s = new SolverSettings();
                    KjException.Check(Native.kj_solver_settings_init(ref s, (uint)Marshal.SizeOf(typeof(SolverSettings))));
                    settings = s;
                }
                return settings.Value;
            }
        }
    }
}
