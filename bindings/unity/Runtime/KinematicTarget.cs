// realvirtual's KinematicTarget: this GameObject's position is where `localPoint` of `targetLink` should be.
using UnityEngine;

namespace KinematicJoints.Unity
{
    [AddComponentMenu("Kinematic Joints/Kinematic Target")]
    public class KinematicTarget : InspectorUnitsBehaviour
    {
        public KinematicMechanism mechanism;
        public Transform targetLink;
        [Tooltip("On the target link, in its local frame, mm")] public Vector3 localPoint;
        public bool trackingActive = true;
        [Tooltip("Read back: the target was met with no drive at a limit")] public bool reachable;
        [Tooltip("Read back: remaining distance, mm")] public float remainingDistance;

        protected override void LengthsFromMetres()
        {
            localPoint = localPoint * (float)UnityFrames.MillimetresPerMetre;
            remainingDistance = UnityFrames.FromLegacyUnits(true, remainingDistance);
        }

        void OnEnable() { if (mechanism != null) mechanism.AddTarget(this); }
        void OnDisable() { if (mechanism != null) mechanism.RemoveTarget(this); }
    }
}
