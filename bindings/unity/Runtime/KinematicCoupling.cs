// An exact equation between two joints' values: value B = ratio x value A + offset, in the inspector's
// units (degrees, millimetres). Gear: turns of B per turn of A; rack and pinion: mm of rack per turn of A.
using UnityEngine;

namespace KinematicJoints.Unity
{
    public enum KinematicCouplingType { Linear = 0, Gear = 1, RackAndPinion = 2 }

    [AddComponentMenu("Kinematic Joints/Kinematic Coupling")]
    public class KinematicCoupling : MonoBehaviour
    {
        public KinematicCouplingType type = KinematicCouplingType.Gear;
        public KinematicJoint jointA, jointB;
        [Tooltip("B per A: deg/deg, mm/deg, deg/mm or mm/mm; gear: turns per turn; rack and pinion: mm per turn")] public float ratio = 1;
        [Tooltip("Degrees, or mm where B slides")] public float offset;

        // 0 for a coupling saved before lengths were millimetres (see KinematicJoint.unitSystem). Its
        // conversion needs its joints' types, so it waits for Awake or the mechanism's Rebuild.
        [SerializeField, HideInInspector] internal int unitSystem;

        void Reset() { unitSystem = UnityFrames.InspectorUnitSystem; }
        void Awake() { ConvertLegacyUnits(); }

        // One without its joints is new (added at run time) or cannot be built: nothing to convert.
        internal void ConvertLegacyUnits()
        {
            if (unitSystem >= UnityFrames.InspectorUnitSystem) return;
            unitSystem = UnityFrames.InspectorUnitSystem;
            if (jointA == null || jointB == null) return;
            bool aSlides = UnityFrames.DrivenCoordinateSlides((int)jointA.type, jointA.coordinate);
            bool bSlides = UnityFrames.DrivenCoordinateSlides((int)jointB.type, jointB.coordinate);
            UnityFrames.CouplingFromLegacyUnits(aSlides, bSlides, ref ratio, ref offset);
        }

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
