// Add this component to an empty GameObject in an empty scene and press Play: it builds the Delta
// robot (DeltaRobotBuilder) and drives its motors along the reference trajectory, one step per
// FixedUpdate; the scene's KinematicScene solves it. Gizmos show its joints.
using UnityEngine;

namespace KinematicJoints.Unity.Samples
{
    [AddComponentMenu("Kinematic Joints/Samples/Delta Robot")]
    public class DeltaRobotSample : MonoBehaviour
    {
        private DeltaRobot delta;
        private int step;

        void Start()
        {
            delta = DeltaRobotBuilder.Build("Delta robot", false);
            delta.Mechanism.transform.SetParent(transform);
        }

        void FixedUpdate()
        {
            if (delta != null) DeltaRobotBuilder.Drive(delta, ++step);
        }
    }
}
