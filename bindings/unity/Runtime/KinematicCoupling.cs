// An exact equation between two joints' values: value B = ratio x value A + offset, in Unity's units
// (degrees, metres). Gear: turns of B per turn of A; rack and pinion: metres of rack per turn of A.
using UnityEngine;

namespace KinematicJoints.Unity
{
    public enum KinematicCouplingType { Linear = 0, Gear = 1, RackAndPinion = 2 }

    [AddComponentMenu("Kinematic Joints/Kinematic Coupling")]
    public class KinematicCoupling : MonoBehaviour
    {
        public KinematicCouplingType type = KinematicCouplingType.Gear;
        public KinematicJoint jointA, jointB;
        public float ratio = 1, offset;

        public CouplingData ToData()
        {
            return new CouplingData
            {
                Name = name, Type = (int)type, JointA = jointA == null ? null : jointA.name, JointB = jointB == null ? null : jointB.name,
                Ratio = ratio, Offset = offset,
            };
        }
    }
}
