// realvirtual's KinematicTarget: this GameObject's position is where `localPoint` of `targetLink` should be.
using UnityEngine;

namespace KinematicJoints.Unity
{
    [AddComponentMenu("Kinematic Joints/Kinematic Target")]
    public class KinematicTarget : MonoBehaviour, ISerializationCallbackReceiver
    {
        public KinematicMechanism mechanism;
        public Transform targetLink;
        [Tooltip("On the target link, in its local frame, mm")] public Vector3 localPoint;
        public bool trackingActive = true;
        [Tooltip("Read back: the target was met with no drive at a limit")] public bool reachable;
        [Tooltip("Read back: remaining distance, mm")] public float remainingDistance;

        // 0 for a target saved before lengths were millimetres (see KinematicJoint.unitSystem).
        [SerializeField, HideInInspector] internal int unitSystem;

        void Reset() { unitSystem = UnityFrames.InspectorUnitSystem; }
        void Awake() { ConvertLegacyUnits(); }
        public void OnBeforeSerialize() { }
        public void OnAfterDeserialize() { ConvertLegacyUnits(); }

        internal void ConvertLegacyUnits()
        {
            if (unitSystem >= UnityFrames.InspectorUnitSystem) return;
            localPoint = localPoint * (float)UnityFrames.MillimetresPerMetre;
            remainingDistance = UnityFrames.FromLegacyUnits(true, remainingDistance);
            unitSystem = UnityFrames.InspectorUnitSystem;
        }

        void OnEnable() { if (mechanism != null) mechanism.AddTarget(this); }
        void OnDisable() { if (mechanism != null) mechanism.RemoveTarget(this); }
    }
}
