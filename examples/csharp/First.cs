// The README's first mechanism in C#: a crank on a motor, turned to 30 degrees.
using System;
using System.Globalization;
using KinematicJoints;

public static class First
{
    public static void Main()
    {
        using (Mechanism m = new Mechanism())
        {
            BodyId crank = m.AddBody("crank", new Vec3(0, 0, 0));
            JointId motor = m.AddJoint("motor", JointType.Revolute, BodyId.World, crank, new Vec3(0, 0, 0), new Vec3(0, 0, 0), new Vec3(0, 0, 1));
            m.SetDrive(motor, 30.0); // degrees
            SolveReport report = m.Solve();
            Quat q = m.GetPose(crank).Rotation;
            CultureInfo c = CultureInfo.InvariantCulture;
            Console.WriteLine(Mechanism.TerminationName(report.Termination) + ": the crank is at " + m.GetValue(motor).ToString("F1", c) +
                              " deg, rotation (" + q.X.ToString("F4", c) + ", " + q.Y.ToString("F4", c) + ", " + q.Z.ToString("F4", c) + ", " +
                              q.W.ToString("F4", c) + ")");
        }
    }
}
