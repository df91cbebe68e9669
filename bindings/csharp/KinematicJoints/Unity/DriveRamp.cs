// A drive that goes to its value at a limited speed and acceleration, as the replaced product's drives
// do: it speeds up at most `acceleration` per second squared, cruises at most at `speed`, and slows
// down in time to stop on the value. Speed 0: it jumps there; acceleration 0: no ramp, only the speed.
namespace KinematicJoints.Unity
{
    public struct DriveRamp
    {
        public double Value;  // where the commanded drive is now
        public double Rate;   // how fast it moves, per second
        public bool Started;

        public void Reset(double value)
        {
            Value = value;
            Rate = 0;
            Started = true;
        }

        // One step of `seconds` towards `target`; returns the commanded value.
        public double Step(double target, double speed, double acceleration, double seconds)
        {
            if (!Started || speed <= 0 || seconds <= 0)
            {
                if (!Started || speed <= 0) Reset(target);
                return Value;
            }
            double distance = target - Value, direction = distance >= 0 ? 1 : -1;
            double wanted = direction * speed, before = Rate;
            if (acceleration > 0)
            {
                // The fastest rate v that still stops on the target: after this step's travel, (before +
                // v) / 2 x seconds, what is left is v^2 / 2a, the stopping distance of steps that each
                // shed acceleration x seconds (the travel taken as the mean of each step's two rates).
                double half = acceleration * seconds / 2, along = System.Math.Max(0, before * direction);
                double left = System.Math.Abs(distance) - along * seconds / 2;
                double stopping = -half + System.Math.Sqrt(System.Math.Max(0, half * half + 2 * acceleration * left));
                wanted = direction * System.Math.Min(speed, stopping);
                Rate += System.Math.Max(-acceleration * seconds, System.Math.Min(acceleration * seconds, wanted - Rate));
            }
            else
            {
                Rate = wanted;
            }
            double next = Value + (acceleration > 0 ? (before + Rate) / 2 : Rate) * seconds;
            if ((target - next) * direction <= 1e-12 * System.Math.Max(1, System.Math.Abs(target)))  // there (or past): on it, at rest
            {
                Value = target;
                Rate = 0;
            }
            else
            {
                Value = next;
            }
            return Value;
        }
    }
}
