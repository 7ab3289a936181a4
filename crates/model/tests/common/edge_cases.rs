//! URDF inertia edge cases shared by the model tests (load / reject) and the dynamics tests
//! (every accepted case must give finite forward dynamics that match CRBA and RNEA).
#![allow(dead_code)]

use lunar_model::BaseKind;

/// A URDF the loader must accept.
#[derive(Debug)]
pub struct Accepted {
    /// Test name (what real description it stands for).
    pub name: &'static str,
    /// Base kind to load with.
    pub base: BaseKind,
    /// The document.
    pub xml: String,
}

/// A URDF the loader must reject, with the element the error must name.
#[derive(Debug)]
pub struct Rejected {
    /// Test name.
    pub name: &'static str,
    /// Base kind to load with.
    pub base: BaseKind,
    /// The document.
    pub xml: String,
    /// Text the message must contain, e.g. "`j2`".
    pub culprit: &'static str,
}

/// `<inertial>` with mass `m`, com `xyz` and diagonal tensor `(ixx, iyy, izz)`.
pub fn inertial(m: f64, xyz: &str, d: [f64; 3]) -> String {
    format!(
        r#"<inertial><origin xyz="{xyz}"/><mass value="{m}"/><inertia ixx="{}" ixy="0" ixz="0" iyy="{}" iyz="0" izz="{}"/></inertial>"#,
        d[0], d[1], d[2]
    )
}

/// A solid 1 kg body with a 0.01 kg·m² isotropic tensor at the link origin.
pub fn solid() -> String {
    inertial(1.0, "0 0 0", [0.01; 3])
}

/// `<joint>` of `ty` from `parent` to `child` at `xyz` along `axis`, limits ±2.
pub fn joint(name: &str, ty: &str, parent: &str, child: &str, xyz: &str, axis: &str) -> String {
    let limit = if ty == "revolute" || ty == "prismatic" {
        r#"<limit lower="-2" upper="2" effort="10" velocity="5"/>"#
    } else {
        ""
    };
    format!(
        r#"<joint name="{name}" type="{ty}"><parent link="{parent}"/><child link="{child}"/><origin xyz="{xyz}"/><axis xyz="{axis}"/>{limit}</joint>"#
    )
}

/// `<robot>` from `(link name, inertial xml)` pairs and joint xml.
pub fn robot(links: &[(&str, String)], joints: &[String]) -> String {
    let mut s = String::from(r#"<robot name="edge">"#);
    for (name, inertial) in links {
        s += &format!(r#"<link name="{name}">{inertial}</link>"#);
    }
    for j in joints {
        s += j;
    }
    s + "</robot>"
}

/// Newly accepted descriptions (mass 0, point masses, PSD tensors on the boundary).
pub fn accepted() -> Vec<Accepted> {
    let none = String::new;
    vec![
        Accepted {
            name: "fixed_arm_with_massless_world_link_and_tool_flange",
            base: BaseKind::Fixed,
            xml: robot(
                &[
                    ("world", inertial(0.0, "0 0 0", [0.0; 3])),
                    ("link1", solid()),
                    ("link2", inertial(0.5, "0.2 0 0", [0.001, 0.01, 0.01])),
                    ("flange", inertial(0.0, "0 0 0", [0.0; 3])),
                    ("tool", none()),
                ],
                &[
                    joint("j1", "revolute", "world", "link1", "0 0 0.1", "0 0 1"),
                    joint("j2", "revolute", "link1", "link2", "0 0 0.2", "0 1 0"),
                    joint(
                        "flange_joint",
                        "fixed",
                        "link2",
                        "flange",
                        "0.4 0 0",
                        "1 0 0",
                    ),
                    joint("tool_joint", "fixed", "flange", "tool", "0.05 0 0", "1 0 0"),
                ],
            ),
        },
        Accepted {
            name: "cart_pole_with_massless_rail_and_point_mass_pole",
            base: BaseKind::Fixed,
            xml: robot(
                &[
                    ("rail", none()),
                    ("cart", inertial(1.0, "0 0 0", [0.01, 0.02, 0.02])),
                    ("pole", inertial(0.1, "0 0 0.5", [0.0; 3])),
                ],
                &[
                    joint("slider", "prismatic", "rail", "cart", "0 0 0", "1 0 0"),
                    joint("hinge", "continuous", "cart", "pole", "0 0 0", "0 1 0"),
                ],
            ),
        },
        Accepted {
            name: "point_mass_pendulum",
            base: BaseKind::Fixed,
            xml: robot(
                &[("base", none()), ("bob", inertial(2.0, "0 0 -1", [0.0; 3]))],
                &[joint("swing", "revolute", "base", "bob", "0 0 0", "1 0 0")],
            ),
        },
        Accepted {
            name: "massless_link_between_orthogonal_joints",
            base: BaseKind::Fixed,
            xml: robot(
                &[
                    ("base", none()),
                    ("yoke", none()),
                    ("arm", inertial(1.0, "0.3 0 0", [0.001, 0.01, 0.01])),
                ],
                &[
                    joint("yaw", "revolute", "base", "yoke", "0 0 0", "0 0 1"),
                    joint("pitch", "revolute", "yoke", "arm", "0 0 0", "0 1 0"),
                ],
            ),
        },
        Accepted {
            name: "thin_rod_on_the_triangle_boundary",
            base: BaseKind::Fixed,
            xml: robot(
                &[
                    ("base", none()),
                    ("rod", inertial(1.0, "0 0 0.5", [0.08, 0.08, 0.0])),
                ],
                &[joint("j", "revolute", "base", "rod", "0 0 0", "1 0 0")],
            ),
        },
        Accepted {
            name: "eigenvalue_negative_within_tolerance",
            base: BaseKind::Fixed,
            xml: robot(
                &[
                    ("base", none()),
                    ("disc", inertial(1.0, "0 0 0", [0.1, 0.1, 0.2 - 1e-9])),
                    ("flat", inertial(1.0, "0 0 0.1", [-1e-9, 0.1, 0.1])),
                ],
                &[
                    joint("spin", "continuous", "base", "disc", "0 0 0", "0 0 1"),
                    joint("tip", "fixed", "disc", "flat", "0 0 0", "0 0 1"),
                ],
            ),
        },
        Accepted {
            name: "fixed_root_inertia_is_never_checked",
            base: BaseKind::Fixed,
            xml: robot(
                &[
                    ("world", inertial(1.0, "0 0 0", [0.1, 0.1, 0.3])),
                    ("pedestal", inertial(1.0, "0 0 0", [-1.0, 0.0, 0.0])),
                    ("link", solid()),
                ],
                &[
                    joint("bolt", "fixed", "world", "pedestal", "0 0 0.1", "1 0 0"),
                    joint("j", "revolute", "pedestal", "link", "0 0 0.1", "1 0 0"),
                ],
            ),
        },
        Accepted {
            name: "rotor_with_inertia_but_no_mass",
            base: BaseKind::Fixed,
            xml: robot(
                &[
                    ("stator", none()),
                    ("rotor", inertial(0.0, "0 0 0", [0.001, 0.001, 0.002])),
                ],
                &[joint(
                    "motor",
                    "continuous",
                    "stator",
                    "rotor",
                    "0 0 0",
                    "0 0 1",
                )],
            ),
        },
        Accepted {
            name: "floating_base_massless_root_with_massive_legs",
            base: BaseKind::Floating,
            xml: robot(
                &[
                    ("base_link", none()),
                    ("trunk", solid()),
                    ("leg_l", inertial(0.5, "0 0 -0.2", [0.002, 0.002, 0.0005])),
                    ("leg_r", inertial(0.5, "0 0 -0.2", [0.002, 0.002, 0.0005])),
                ],
                &[
                    joint(
                        "base_to_trunk",
                        "fixed",
                        "base_link",
                        "trunk",
                        "0 0 0",
                        "1 0 0",
                    ),
                    joint("hip_l", "revolute", "trunk", "leg_l", "0 0.1 0", "0 1 0"),
                    joint("hip_r", "revolute", "trunk", "leg_r", "0 -0.1 0", "0 1 0"),
                ],
            ),
        },
        Accepted {
            name: "floating_point_masses_spread_in_3d",
            base: BaseKind::Floating,
            xml: robot(
                &[
                    ("hub", inertial(1.0, "0 0 0", [0.0; 3])),
                    ("a", inertial(1.0, "0 0 0", [0.0; 3])),
                    ("b", inertial(1.0, "0 0 0", [0.0; 3])),
                    ("c", inertial(1.0, "0 0.2 0", [0.0; 3])),
                ],
                &[
                    joint("ja", "fixed", "hub", "a", "1 0 0", "1 0 0"),
                    joint("jb", "fixed", "hub", "b", "0 1 0", "1 0 0"),
                    joint("jc", "revolute", "hub", "c", "0 0 1", "1 0 0"),
                ],
            ),
        },
    ]
}

/// Newly rejected descriptions: every joint must move inertia, tensors must be physical.
pub fn rejected() -> Vec<Rejected> {
    let none = String::new;
    vec![
        Rejected {
            name: "massless_movable_leaf",
            base: BaseKind::Fixed,
            xml: robot(
                &[("base", solid()), ("finger", none())],
                &[joint(
                    "finger_joint",
                    "revolute",
                    "base",
                    "finger",
                    "0 0 0",
                    "0 1 0",
                )],
            ),
            culprit: "`finger_joint`",
        },
        Rejected {
            name: "massless_movable_leaf_on_floating_base",
            base: BaseKind::Floating,
            xml: robot(
                &[("base", solid()), ("finger", none())],
                &[joint(
                    "finger_joint",
                    "prismatic",
                    "base",
                    "finger",
                    "0 0 0",
                    "1 0 0",
                )],
            ),
            culprit: "`finger_joint`",
        },
        Rejected {
            name: "point_mass_on_the_joint_axis",
            base: BaseKind::Fixed,
            xml: robot(
                &[
                    ("base", none()),
                    ("bead", inertial(1.0, "0 0 0.3", [0.0; 3])),
                ],
                &[joint(
                    "spin",
                    "continuous",
                    "base",
                    "bead",
                    "0 0 0",
                    "0 0 1",
                )],
            ),
            culprit: "`spin`",
        },
        Rejected {
            name: "massless_link_before_a_coaxial_joint",
            base: BaseKind::Fixed,
            xml: robot(
                &[("base", none()), ("sleeve", none()), ("wheel", solid())],
                &[
                    joint("outer", "revolute", "base", "sleeve", "0 0 0", "0 0 1"),
                    joint("inner", "continuous", "sleeve", "wheel", "0 0 0.1", "0 0 1"),
                ],
            ),
            culprit: "`outer`",
        },
        Rejected {
            name: "floating_single_point_mass",
            base: BaseKind::Floating,
            xml: robot(&[("ball", inertial(1.0, "0 0 0", [0.0; 3]))], &[]),
            culprit: "`root`",
        },
        Rejected {
            name: "floating_massless_robot",
            base: BaseKind::Floating,
            xml: robot(&[("ghost", none())], &[]),
            culprit: "`root`",
        },
        Rejected {
            name: "eigenvalue_negative_beyond_tolerance",
            base: BaseKind::Fixed,
            xml: robot(
                &[
                    ("base", none()),
                    ("bad", inertial(1.0, "0 0 0", [-1e-4, 0.1, 0.1])),
                ],
                &[joint("j", "revolute", "base", "bad", "0 0 0", "0 1 0")],
            ),
            culprit: "`bad`",
        },
        Rejected {
            name: "wheel_with_absurdly_small_spin_inertia",
            base: BaseKind::Floating,
            xml: robot(
                &[
                    ("chassis", solid()),
                    ("wheel", inertial(1.0, "0 0 0", [1.0, 1.0, 1e-300])),
                    ("arm", inertial(1.0, "0.3 0 0", [0.01; 3])),
                ],
                &[
                    joint("axle", "continuous", "chassis", "wheel", "0 0 0", "0 0 1"),
                    joint("shoulder", "revolute", "chassis", "arm", "0 0 0.1", "0 1 0"),
                ],
            ),
            culprit: "`axle`",
        },
        Rejected {
            name: "absurd_mass",
            base: BaseKind::Fixed,
            xml: robot(
                &[
                    ("base", none()),
                    ("heavy", inertial(1e5, "0 0 0", [1.0; 3])),
                ],
                &[joint("j", "revolute", "base", "heavy", "0 0 0", "0 1 0")],
            ),
            culprit: "`heavy`",
        },
        Rejected {
            name: "absurd_joint_offset",
            base: BaseKind::Floating,
            xml: robot(
                &[("base", solid()), ("far", solid())],
                &[joint("j", "revolute", "base", "far", "0 1e6 0", "0 1 0")],
            ),
            culprit: "`j`",
        },
        Rejected {
            name: "absurd_lower_limit_on_the_upper_side",
            base: BaseKind::Fixed,
            xml: robot(
                &[("base", none()), ("slider", solid())],
                &[String::from(
                    r#"<joint name="rail" type="prismatic"><parent link="base"/><child link="slider"/><axis xyz="1 0 0"/><limit lower="1e8" upper="1e9" effort="1" velocity="1"/></joint>"#,
                )],
            ),
            culprit: "`rail`",
        },
        Rejected {
            name: "eigenvalue_negative_on_a_floating_root",
            base: BaseKind::Floating,
            xml: robot(
                &[
                    ("trunk", inertial(5.0, "0 0 0", [-0.02, 0.05, 0.06])),
                    ("leg", inertial(0.5, "0 0 -0.2", [0.002, 0.002, 0.0005])),
                ],
                &[joint("hip", "revolute", "trunk", "leg", "0 0 0", "0 1 0")],
            ),
            culprit: "`trunk`",
        },
        Rejected {
            name: "eigenvalue_negative_on_a_welded_link_beyond_what_the_body_absorbs",
            base: BaseKind::Floating,
            xml: robot(
                &[
                    ("trunk", solid()),
                    ("plate", inertial(0.1, "0 0 0", [-0.05, 0.01, 0.01])),
                ],
                &[joint("bolt", "fixed", "trunk", "plate", "0 0 0.1", "1 0 0")],
            ),
            culprit: "`plate`",
        },
        Rejected {
            name: "negative_mass_with_zero_tensor",
            base: BaseKind::Fixed,
            xml: robot(
                &[("base", none()), ("neg", inertial(-1.0, "0 0 0", [0.0; 3]))],
                &[joint("j", "revolute", "base", "neg", "0 0 0", "0 1 0")],
            ),
            culprit: "`neg`",
        },
    ]
}

/// A URDF the loader accepts with a warning (issue 27), and the text that warning must contain.
#[derive(Debug)]
pub struct Warned {
    /// Test name (the real description it stands for).
    pub name: &'static str,
    /// Base kind to load with.
    pub base: BaseKind,
    /// The document.
    pub xml: String,
    /// Text the one warning must contain, e.g. "`odd`".
    pub culprit: &'static str,
    /// Whether [`lunar_model::InertiaPolicy::Strict`] refuses it (an inertia finding).
    pub inertia: bool,
}

/// Non-physical but harmless descriptions: they load with exactly one warning.
pub fn warned() -> Vec<Warned> {
    let none = String::new;
    // a 50 g point mass whose `ixz` is 1.4e-20: eigenvalues ±1.4e-20
    let speck = r#"<inertial><origin xyz="0 0 -0.2"/><mass value="0.05"/><inertia ixx="0" ixy="0" ixz="1.4e-20" iyy="0" iyz="0" izz="0"/></inertial>"#;
    vec![
        Warned {
            name: "triangle_inequality_violated",
            base: BaseKind::Fixed,
            xml: robot(
                &[
                    ("base", none()),
                    ("odd", inertial(1.0, "0 0 0", [0.1, 0.1, 0.3])),
                ],
                &[joint("j", "revolute", "base", "odd", "0 0 0", "1 0 0")],
            ),
            culprit: "`odd`",
            inertia: true,
        },
        Warned {
            name: "triangle_inequality_violated_on_a_floating_root",
            base: BaseKind::Floating,
            xml: robot(&[("trunk", inertial(1.0, "0 0 0", [0.1, 0.1, 0.3]))], &[]),
            culprit: "`trunk`",
            inertia: true,
        },
        Warned {
            name: "cad_inertia_80_percent_off_the_triangle_inequality",
            base: BaseKind::Floating,
            xml: robot(
                &[
                    ("trunk", solid()),
                    ("thigh", inertial(1.0, "0 0 -0.1", [0.001, 0.001, 0.0036])),
                ],
                &[joint("hip", "revolute", "trunk", "thigh", "0 0 0", "0 1 0")],
            ),
            culprit: "`thigh`",
            inertia: true,
        },
        Warned {
            name: "point_mass_with_a_rounding_product_of_inertia",
            base: BaseKind::Fixed,
            xml: robot(
                &[("base", none()), ("bob", speck.to_string())],
                &[joint("swing", "revolute", "base", "bob", "0 0 0", "1 0 0")],
            ),
            culprit: "`bob`",
            inertia: true,
        },
        Warned {
            name: "unbounded_written_as_1e16",
            base: BaseKind::Fixed,
            xml: robot(
                &[("base", none()), ("slider", solid())],
                &[String::from(
                    r#"<joint name="rail" type="prismatic"><parent link="base"/><child link="slider"/><axis xyz="1 0 0"/><limit lower="-1e16" upper="1" effort="1" velocity="1"/></joint>"#,
                )],
            ),
            culprit: "`rail`",
            inertia: false,
        },
        Warned {
            name: "absurd_prismatic_limit",
            base: BaseKind::Fixed,
            xml: robot(
                &[("base", none()), ("slider", solid())],
                &[String::from(
                    r#"<joint name="rail" type="prismatic"><parent link="base"/><child link="slider"/><axis xyz="1 0 0"/><limit lower="-1e8" upper="1" effort="1" velocity="1"/></joint>"#,
                )],
            ),
            culprit: "`rail`",
            inertia: false,
        },
    ]
}
