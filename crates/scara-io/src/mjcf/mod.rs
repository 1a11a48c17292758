//! MuJoCo's MJCF models: the file parsed once as XML by the URDF reader's
//! parser and limits, its `<include>`s read from its folder, the compiler's
//! rules and the `<default>` classes applied as MuJoCo's compiler applies
//! them, and the bodies turned into the links and joints the URDF reader
//! makes, so that one tree, one validation and one set of warnings builds
//! both.
//!
//! How MuJoCo's model maps onto scara's:
//!
//! - a body is a link, its frame the body frame; a body without joints is
//!   welded to its parent, as a URDF fixed joint is;
//! - a body with several joints becomes a chain: each joint but the last
//!   moves a massless link of its own (named after the joint), the last
//!   moves the body, and each turns about its `pos` and `axis` in the frame
//!   the joints before it have moved, as `mj_kinematics` composes them;
//! - q is MuJoCo's `qpos`: a joint's `ref` is folded into its placement, so
//!   the body sits as written at q = ref;
//! - `damping` is viscous friction, `frictionloss` Coulomb friction both
//!   ways, `armature` the joint's armature; a `<motor>`'s `gear` is the
//!   drive's gear ratio and its `forcerange` and `ctrlrange` (times the
//!   gear), with the joint's `actuatorfrcrange`, the effort limit, where
//!   they are symmetric;
//! - `<site>`s are named frames on their bodies, and `<option gravity>` the
//!   gravity (MuJoCo's 9.81 m/s² without one).
//!
//! The writer ([`to_mjcf`]) maps scara's robots back the same way, and
//! checks what it writes by the reader's own steps.

use std::cell::RefCell;
use std::collections::HashMap;
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use roxmltree::{Document, Node};
use scara_core::nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use crate::build::Built;
use crate::error::{ErrorKind, LoadError, Result};
use crate::file::{confined, read_text, Refused, MAX_FILE_BYTES};
use crate::urdf::document::{attribute, head, is, numbers, parse, quoted, Dialect, Site};

mod bodies;
mod orientation;
mod write;

pub use write::to_mjcf;

use orientation::Angles;

/// The most files a model may include, its own included files' included
/// files counted: a bound on the work a hostile model can ask for.
const MAX_INCLUDES: usize = 100;

/// Whether the document is an MJCF model.
pub(crate) fn is_model(doc: &Document<'_>) -> bool {
    is(doc.root_element(), "mujoco")
}

/// The error of a document given as MJCF that is none.
pub(crate) fn not_a_model(doc: &Document<'_>) -> LoadError {
    let root = doc.root_element();
    LoadError::new(
        ErrorKind::Format,
        format!("the root element is <{}>, not <mujoco>", root.tag_name().name().chars().take(64).collect::<String>()),
    )
    .with_help(Dialect::Mjcf.help())
    .with_span(head(root))
}

/// Loads a robot from an MJCF model's text, parsed once as `doc`; its
/// `<include>`s are read from the folder of `path`.
pub(crate) fn load(doc: &Document<'_>, text: &Arc<str>, path: Option<&Path>) -> Result<Built> {
    let files = Included::collect(doc, path)?;
    let docs: Vec<Document<'_>> = files
        .iter()
        .map(|f| parse(&f.text, Dialect::Mjcf).map_err(|e| e.with_source(&f.text).with_path(&f.shown)))
        .collect::<Result<_>>()?;
    let model = Model::new(doc, &docs, &files)?;
    bodies::build(&model, text)
}

/// A file an `<include>` names, read.
struct Included {
    /// Its path as messages show it.
    shown: PathBuf,
    text: Arc<str>,
    /// The `<include>` in the model's own file that brought it in (itself or
    /// through the files it includes): where the tree's faults in it are shown.
    span: Range<usize>,
    /// The `<include>` that names it: the file it is in (`None`: the
    /// model's own) and where it starts there.
    from: Option<usize>,
    at: usize,
}

impl Included {
    /// Every file the model includes, in the order MuJoCo reads them, each
    /// read once: confined to the model's folder, of the robot file's size
    /// limit together, each once (a second include of a file is an error, as
    /// in MuJoCo, and so no include can loop).
    fn collect(doc: &Document<'_>, path: Option<&Path>) -> Result<Vec<Included>> {
        let dir = path.and_then(Path::parent);
        let own = path.and_then(|p| std::fs::canonicalize(p).ok());
        let mut files: Vec<Included> = Vec::new();
        let mut seen: HashMap<PathBuf, usize> = HashMap::new();
        let mut total = doc.input_text().len();
        let mut pending: Vec<Pending> = includes(doc)
            .into_iter()
            .map(|(name, span)| Pending { from: None, name, in_model: span.clone(), span })
            .rev()
            .collect();
        while let Some(Pending { from, name, span, in_model }) = pending.pop() {
            let refuse = |message: String| {
                let e = LoadError::new(ErrorKind::Format, message).with_quantity("include").with_span(span.clone());
                match from {
                    Some(k) => e.with_source(&files[k].text).with_path(&files[k].shown),
                    None => e,
                }
            };
            if files.len() == MAX_INCLUDES {
                return Err(refuse(format!("the model includes more than {MAX_INCLUDES} files")));
            }
            let real = confined(dir, &name).map_err(|refused| match refused {
                Refused::Outside(_) => refuse(format!(
                    "<include file={}> lies outside the model's folder {}: files a model names are read from its \
                     folder and below only",
                    quoted(&name),
                    quoted(&dir.filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new(".")).display().to_string())
                )),
                Refused::Missing(p) => {
                    refuse(format!("cannot read the included file {}: no such file", quoted(&p.display().to_string())))
                }
            })?;
            if own.as_ref() == Some(&real) {
                return Err(refuse(format!("<include file={}> includes the model's own file", quoted(&name))));
            }
            if let Some(&first) = seen.get(&real) {
                return Err(refuse(format!(
                    "<include file={}> includes {} a second time: a model includes each file once",
                    quoted(&name),
                    quoted(&files[first].shown.display().to_string())
                )));
            }
            let shown = dir.map_or_else(|| PathBuf::from(&name), |d| d.join(&name));
            let text = read_text(&real, "robot file", MAX_FILE_BYTES)
                .map_err(|e| refuse(format!("included file {}: {}", quoted(&name), e.message)))?;
            total += text.len();
            if total as u64 > MAX_FILE_BYTES {
                return Err(refuse(format!(
                    "the model and the files it includes hold more than {} MiB: too large for a robot",
                    MAX_FILE_BYTES >> 20
                )));
            }
            let text: Arc<str> = Arc::from(text.as_str());
            // Parsed here for the files it includes in turn, and again with the others for the model.
            let nested = {
                let doc = parse(&text, Dialect::Mjcf).map_err(|e| e.with_source(&text).with_path(&shown))?;
                includes(&doc)
            };
            let k = files.len();
            seen.insert(real, k);
            files.push(Included { shown, text, span: in_model.clone(), from, at: span.start });
            pending.extend(nested.into_iter().rev().map(|(name, span)| Pending {
                from: Some(k),
                name,
                span,
                in_model: in_model.clone(),
            }));
        }
        Ok(files)
    }
}

/// An `<include>` met, its file not yet read.
struct Pending {
    /// The included file that holds it; `None`: the model's own.
    from: Option<usize>,
    /// The file it names.
    name: String,
    /// The element's span in the file that holds it.
    span: Range<usize>,
    /// The span of the `<include>` in the model's own file that led to it.
    in_model: Range<usize>,
}

/// The `file` of each `<include>` in the document, with the element's span.
fn includes(doc: &Document<'_>) -> Vec<(String, Range<usize>)> {
    doc.descendants()
        .filter(|n| is(*n, "include"))
        .map(|n| (n.attribute("file").unwrap_or("").to_string(), head(n)))
        .collect()
}

/// `<compiler inertiafromgeom>`.
#[derive(Clone, Copy, PartialEq, Eq)]
enum FromGeoms {
    /// Never: a body without `<inertial>` is massless.
    Never,
    /// Always, over any `<inertial>`.
    Always,
    /// Where a body has no `<inertial>` (MuJoCo's default).
    Auto,
}

/// The `<compiler>` settings scara applies, with MuJoCo's defaults.
struct Compiler {
    angles: Angles,
    autolimits: bool,
    from_geoms: FromGeoms,
    boundmass: f64,
    boundinertia: f64,
    balanceinertia: bool,
    /// The geom groups whose geoms make a body's inertia.
    groups: [f64; 2],
    /// Every mass scaled so that they sum to this, when positive.
    settotalmass: f64,
}

/// A `<default>` class: the default elements it holds by tag, in file order
/// (the top class, `main`, may be given by several top-level `<default>`s,
/// later ones overriding), and the class it is nested in.
struct Class<'a, 'i> {
    elements: HashMap<&'a str, Vec<Node<'a, 'i>>>,
    parent: Option<usize>,
}

/// The deepest nesting of `<default>` classes, and the most classes (models
/// have tens): bounds on the work of looking attributes up in them.
const MAX_CLASS_DEPTH: usize = 64;
const MAX_CLASSES: usize = 10_000;

/// The key of a default element's tag: every actuator element of a class
/// sets the one actuator default.
fn default_key(tag: &str) -> &str {
    if ACTUATORS.contains(&tag) {
        "general"
    } else {
        tag
    }
}

/// An attribute looked up in a class: the class, the element's key (see
/// [`default_key`]) and the attribute.
type Lookup<'a> = (usize, &'a str, String);

/// An MJCF model, its includes spliced in where they stand: the compiler,
/// the default classes, and what the bodies are read with.
pub(super) struct Model<'a, 'i> {
    root: Node<'a, 'i>,
    docs: &'a [Document<'i>],
    files: &'a [Included],
    compiler: Compiler,
    classes: Vec<Class<'a, 'i>>,
    class_index: HashMap<&'a str, usize>,
    /// The default element that gives each (class, element key, attribute)
    /// looked up so far, so that each is looked for up the classes once.
    found: RefCell<HashMap<Lookup<'a>, Option<Node<'a, 'i>>>>,
}

/// The tags of `<default>`'s actuator elements, each setting the one
/// actuator default of its class.
const ACTUATORS: [&str; 10] =
    ["general", "motor", "position", "velocity", "intvelocity", "damper", "cylinder", "muscle", "adhesion", "plugin"];

impl<'a, 'i> Model<'a, 'i> {
    fn new(doc: &'a Document<'i>, docs: &'a [Document<'i>], files: &'a [Included]) -> Result<Self> {
        let root = doc.root_element();
        let mut model = Model {
            root,
            docs,
            files,
            compiler: Compiler {
                angles: Angles { degree: true, eulerseq: *b"xyz" },
                autolimits: true,
                from_geoms: FromGeoms::Auto,
                boundmass: 0.0,
                boundinertia: 0.0,
                balanceinertia: false,
                groups: [0.0, 5.0],
                settotalmass: -1.0,
            },
            classes: Vec::new(),
            class_index: HashMap::new(),
            found: RefCell::new(HashMap::new()),
        };
        // MuJoCo reads every <compiler> before the rest, later ones overriding.
        for node in model.children(root).into_iter().filter(|n| is(*n, "compiler")) {
            model.compiler(node)?;
        }
        for node in model.children(root).into_iter().filter(|n| is(*n, "default")) {
            model.defaults(node)?;
        }
        Ok(model)
    }

    /// The element children of `node`, each `<include>` replaced by the
    /// children of its file's `<mujoco>`, as MuJoCo splices them.
    pub(super) fn children(&self, node: Node<'a, 'i>) -> Vec<Node<'a, 'i>> {
        let mut out = Vec::new();
        let mut stack: Vec<Node<'a, 'i>> = node.children().filter(Node::is_element).collect();
        stack.reverse();
        while let Some(n) = stack.pop() {
            if !is(n, "include") {
                out.push(n);
                continue;
            }
            if let Some(doc) = self.included(n) {
                stack.extend(
                    doc.root_element().children().filter(Node::is_element).collect::<Vec<_>>().into_iter().rev(),
                );
            }
        }
        out
    }

    /// The document an `<include>` brought in.
    fn included(&self, include: Node<'a, 'i>) -> Option<&'a Document<'i>> {
        let from = self.file_of(include);
        let k = self.files.iter().position(|f| f.from == from && f.at == include.range().start)?;
        self.docs.get(k)
    }

    /// The included file that holds `node`; `None` for the model's own.
    fn file_of(&self, node: Node<'a, 'i>) -> Option<usize> {
        self.docs.iter().position(|d| std::ptr::eq(d, node.document()))
    }

    /// An error about `node`, given the file it is in when that is an included one.
    pub(super) fn at(&self, node: Node<'a, 'i>, e: LoadError) -> LoadError {
        match self.file_of(node) {
            Some(k) if !e.has_source() => e.with_source(&self.files[k].text).with_path(&self.files[k].shown),
            _ => e,
        }
    }

    /// Where the tree's faults about `node` are shown in the model's own
    /// file: at the element, or at the `<include>` that brought it in.
    pub(super) fn span(&self, node: Node<'a, 'i>) -> Range<usize> {
        match self.file_of(node) {
            Some(k) => self.files[k].span.clone(),
            None => head(node),
        }
    }

    fn compiler(&mut self, node: Node<'a, 'i>) -> Result<()> {
        let site = Site::Model;
        let c = &mut self.compiler;
        if let Some(angle) = word(node, "angle", &["degree", "radian"], site)? {
            c.angles.degree = angle == "degree";
        }
        if let Some(a) = attribute(node, "eulerseq") {
            let seq = a.value().as_bytes();
            if seq.len() != 3 || !seq.iter().all(|b| b"xyzXYZ".contains(b)) {
                return Err(site
                    .error(
                        ErrorKind::Format,
                        format!("<compiler eulerseq={}>: not three of x, y, z, X, Y, Z", quoted(a.value())),
                    )
                    .with_quantity("eulerseq")
                    .with_help("three of x, y, z (about the moving axes) or X, Y, Z (about the fixed ones)")
                    .with_span(a.range_value()));
            }
            c.angles.eulerseq = [seq[0], seq[1], seq[2]];
        }
        if let Some(v) = word(node, "autolimits", &["true", "false"], site)? {
            c.autolimits = v == "true";
        }
        if let Some(v) = word(node, "inertiafromgeom", &["false", "true", "auto"], site)? {
            c.from_geoms = match v {
                "false" => FromGeoms::Never,
                "true" => FromGeoms::Always,
                _ => FromGeoms::Auto,
            };
        }
        if let Some(v) = word(node, "balanceinertia", &["true", "false"], site)? {
            c.balanceinertia = v == "true";
        }
        for (attr, value) in [("boundmass", &mut c.boundmass), ("boundinertia", &mut c.boundinertia)] {
            if let Some([v]) = numbers::<1>(node, attr, site)? {
                *value = v;
            }
        }
        if let Some([v]) = numbers::<1>(node, "settotalmass", site)? {
            c.settotalmass = v;
        }
        if let Some(groups) = numbers::<2>(node, "inertiagrouprange", site)? {
            c.groups = groups;
        }
        Ok(())
    }

    /// Reads a top-level `<default>` and the classes nested in it, without recursion.
    fn defaults(&mut self, top: Node<'a, 'i>) -> Result<()> {
        let mut stack = vec![(top, None, 1)];
        while let Some((node, parent, depth)) = stack.pop() {
            let fault = |message: String| {
                Site::Model.error(ErrorKind::Format, message).with_quantity("class").with_span(head(node))
            };
            if depth > MAX_CLASS_DEPTH {
                return Err(self.at(node, fault(format!("<default> classes nest more than {MAX_CLASS_DEPTH} deep"))));
            }
            let name = match (attribute(node, "class"), parent) {
                (Some(a), _) => a.value(),
                (None, None) => "main",
                (None, Some(_)) => return Err(self.at(node, fault("a nested <default> has no class attribute".into()))),
            };
            let k = match self.class_index.get(name) {
                // Top-level <default>s all set the class "main".
                Some(&main) if parent.is_none() && name == "main" => main,
                Some(_) => {
                    let e = fault(format!("two default classes are named {}", quoted(name)))
                        .with_help("every <default class> has a name of its own; the top one is \"main\"");
                    return Err(self.at(node, e));
                }
                None if self.classes.len() == MAX_CLASSES => {
                    return Err(self.at(node, fault(format!("the model has more than {MAX_CLASSES} default classes"))))
                }
                None => {
                    self.class_index.insert(name, self.classes.len());
                    self.classes.push(Class { elements: HashMap::new(), parent });
                    self.classes.len() - 1
                }
            };
            let children = self.children(node);
            for child in &children {
                if !is(*child, "default") {
                    self.classes[k].elements.entry(default_key(child.tag_name().name())).or_default().push(*child);
                }
            }
            stack.extend(children.into_iter().rev().filter(|c| is(*c, "default")).map(|c| (c, Some(k), depth + 1)));
        }
        Ok(())
    }

    /// The class an element takes: its own `class`, else the `childclass`
    /// of the bodies around it (`inherited`), else `main`.
    pub(super) fn class_of(
        &self,
        node: Node<'a, 'i>,
        inherited: Option<usize>,
        site: Site<'_>,
    ) -> Result<Option<usize>> {
        match attribute(node, "class") {
            Some(a) => self.class_named(node, a, site).map(Some),
            None => Ok(inherited.or_else(|| self.class_index.get("main").copied())),
        }
    }

    /// The class an attribute (`class` or `childclass`) names.
    pub(super) fn class_named(
        &self,
        node: Node<'a, 'i>,
        a: roxmltree::Attribute<'a, 'i>,
        site: Site<'_>,
    ) -> Result<usize> {
        self.class_index.get(a.value()).copied().ok_or_else(|| {
            self.at(
                node,
                site.error(
                    ErrorKind::Format,
                    format!("<{} {}={}> names no default class", node.tag_name().name(), a.name(), quoted(a.value())),
                )
                .with_quantity(a.name())
                .with_help("a class of a <default class=\"…\"> element")
                .with_span(a.range_value()),
            )
        })
    }

    /// The element that holds `attr` for `node`: itself, or the `<tag>` (one
    /// of `tags`) of its class or of a class that class is nested in.
    pub(super) fn holder(&self, node: Node<'a, 'i>, class: Option<usize>, attr: &str) -> Option<Node<'a, 'i>> {
        if attribute(node, attr).is_some() {
            return Some(node);
        }
        let key = default_key(node.tag_name().name());
        let class = class?;
        if let Some(found) = self.found.borrow().get(&(class, key, attr.to_string())) {
            return *found;
        }
        let elements = self.classes[class].elements.get(key).into_iter().flatten();
        // A later default element of a class overrides an earlier one.
        let found = match elements.rev().find(|d| attribute(**d, attr).is_some()) {
            Some(own) => Some(*own),
            None => self.classes[class].parent.and_then(|parent| self.holder(node, Some(parent), attr)),
        };
        self.found.borrow_mut().insert((class, key, attr.to_string()), found);
        found
    }

    /// `attr` of `node` or its class, as `fewest` to `K` numbers.
    pub(super) fn numbers<const K: usize>(
        &self,
        node: Node<'a, 'i>,
        class: Option<usize>,
        attr: &str,
        site: Site<'_>,
        fewest: usize,
    ) -> Result<Option<([f64; K], usize)>> {
        let Some(holder) = self.holder(node, class, attr) else { return Ok(None) };
        crate::urdf::document::numbers_between::<K>(holder, attr, site, fewest).map_err(|e| self.at(holder, e))
    }

    /// The pose `pos` and an orientation give `node`, from itself or its
    /// class (`None` for elements without defaults: bodies, frames).
    pub(super) fn pose(&self, node: Node<'a, 'i>, class: Option<usize>, site: Site<'_>) -> Result<Isometry3<f64>> {
        let position = self.numbers::<3>(node, class, "pos", site, 3)?.map_or([0.0; 3], |(p, _)| p);
        // The first of the element and its classes to give an orientation gives it.
        let oriented = std::iter::once(node)
            .chain(orientation::FORMS.iter().filter_map(|form| self.holder(node, class, form)))
            .find(|n| orientation::FORMS.iter().any(|form| n.has_attribute(*form)));
        let rotation = match oriented {
            Some(holder) => self.compiler.angles.of(holder, site).map_err(|e| self.at(holder, e))?,
            None => UnitQuaternion::identity(),
        };
        Ok(Isometry3::from_parts(Translation3::from(Vector3::from(position)), rotation))
    }

    /// `attr` of `node` or its class as one number.
    pub(super) fn number(
        &self,
        node: Node<'a, 'i>,
        class: Option<usize>,
        attr: &str,
        site: Site<'_>,
    ) -> Result<Option<f64>> {
        Ok(self.numbers::<1>(node, class, attr, site, 1)?.map(|([v], _)| v))
    }

    /// `attr` of `node` or its class, one of `allowed`.
    pub(super) fn word(
        &self,
        node: Node<'a, 'i>,
        class: Option<usize>,
        attr: &str,
        allowed: &[&str],
        site: Site<'_>,
    ) -> Result<Option<&'a str>> {
        let Some(holder) = self.holder(node, class, attr) else { return Ok(None) };
        word(holder, attr, allowed, site).map_err(|e| self.at(holder, e))
    }
}

/// `attr` of `node`, one of `allowed`.
fn word<'a>(node: Node<'a, '_>, attr: &str, allowed: &[&str], site: Site<'_>) -> Result<Option<&'a str>> {
    let Some(a) = attribute(node, attr) else { return Ok(None) };
    if allowed.contains(&a.value()) {
        return Ok(Some(a.value()));
    }
    let listed: Vec<String> = allowed.iter().map(|w| format!("\"{w}\"")).collect();
    Err(site
        .error(
            ErrorKind::Format,
            format!("<{} {attr}={}> is not one of {}", node.tag_name().name(), quoted(a.value()), listed.join(", ")),
        )
        .with_quantity(attr)
        .with_help(format!("{attr}={}", listed.join(" or ")))
        .with_span(a.range_value()))
}
