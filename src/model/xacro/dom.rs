//! The element tree the expander reads and writes: one arena for every parsed file and every
//! expanded node, each node knowing the file and line it came from.
//!
//! Names are kept as written (`xacro:if`, `drake:joint`): ROS xacro recognises its directives
//! by the literal `xacro:` prefix, whatever URI the prefix is bound to. Namespace declarations
//! are kept as `xmlns:*` attributes of the element that declares them, as in the DOM xacro uses.

use super::limits::Limits;
use crate::error::{Error, Location, Result};
use std::rc::Rc;

/// Index of a node in [`Dom::nodes`].
pub type NodeId = u32;

/// An element: name as written, attributes in source order, children.
#[derive(Clone)]
pub struct Element {
    /// Qualified name, e.g. `link`, `xacro:macro`, `gazebo:plugin`.
    pub name: Rc<str>,
    /// Attributes (qualified names), `xmlns:*` declarations included.
    pub attrs: Vec<(Rc<str>, Rc<str>)>,
    /// Child nodes.
    pub children: Vec<NodeId>,
}

impl Element {
    /// The value of an attribute.
    pub fn attr(&self, name: &str) -> Option<&Rc<str>> {
        self.attrs
            .iter()
            .find(|(n, _)| &**n == name)
            .map(|(_, v)| v)
    }
}

/// What a node is.
#[derive(Clone)]
pub enum Kind {
    /// An element.
    Element(Element),
    /// Character data (entities resolved).
    Text(Rc<str>),
    /// A comment's text.
    Comment(Rc<str>),
}

/// A node and where it came from.
#[derive(Clone)]
pub struct Node {
    /// What it is.
    pub kind: Kind,
    /// Index into the expander's file list.
    pub file: u32,
    /// 1-based source line.
    pub line: u32,
}

/// The node arena.
#[derive(Default)]
pub struct Dom {
    /// Every node.
    pub nodes: Vec<Node>,
}

/// Byte offsets of line starts, for O(log n) line numbers.
pub struct LineIndex {
    starts: Vec<usize>,
}

impl LineIndex {
    /// Indexes `text`.
    pub fn new(text: &str) -> Self {
        let mut starts = vec![0];
        starts.extend(
            text.bytes()
                .enumerate()
                .filter(|(_, b)| *b == b'\n')
                .map(|(i, _)| i + 1),
        );
        LineIndex { starts }
    }

    /// The 1-based line of a byte offset.
    pub fn line(&self, pos: usize) -> u32 {
        self.starts.partition_point(|&s| s <= pos) as u32
    }
}

impl Dom {
    /// Adds a node.
    pub fn push(&mut self, kind: Kind, file: u32, line: u32) -> NodeId {
        self.nodes.push(Node { kind, file, line });
        (self.nodes.len() - 1) as NodeId
    }

    /// The node.
    pub fn node(&self, id: NodeId) -> &Node {
        &self.nodes[id as usize]
    }

    /// The element of a node, if it is one.
    pub fn element(&self, id: NodeId) -> Option<&Element> {
        match &self.nodes[id as usize].kind {
            Kind::Element(e) => Some(e),
            _ => None,
        }
    }

    /// Parses `text` (file number `file`, named `name` in messages) into the arena and returns
    /// the document element. The walk is iterative; elements nested deeper than the limit are
    /// refused before anything else happens.
    pub fn parse(&mut self, text: &str, file: u32, name: &str, limits: &Limits) -> Result<NodeId> {
        // A design study expands the same files thousands of times: the converted nodes of a
        // document are kept per thread (by its text, name and depth limit) and appended with
        // their ids shifted. Errors are not kept.
        let cached = PARSED_DOCS.with(|c| {
            c.borrow().get(text).and_then(|v| {
                v.iter()
                    .find(|(n, d, _)| n == name && *d == limits.max_depth)
                    .map(|(_, _, p)| p.clone())
            })
        });
        let (nodes, root) = match cached {
            Some(v) => v,
            None => {
                let mut sub = Dom::default();
                let doc = parse_xml(text, name)?;
                let lines = LineIndex::new(text);
                let root = sub.convert(doc.root_element(), 0, &lines, name, limits)?;
                let v = (std::rc::Rc::new(sub.nodes), root);
                PARSED_DOCS.with(|c| {
                    let mut c = c.borrow_mut();
                    if c.len() >= 256 {
                        c.clear();
                    }
                    c.entry(text.to_string()).or_default().push((
                        name.to_string(),
                        limits.max_depth,
                        v.clone(),
                    ));
                });
                v
            }
        };
        let base = self.nodes.len() as NodeId;
        self.nodes.reserve(nodes.len());
        for n in nodes.iter() {
            let mut n = n.clone();
            n.file = file;
            if let Kind::Element(e) = &mut n.kind {
                for c in e.children.iter_mut() {
                    *c += base;
                }
            }
            self.nodes.push(n);
        }
        Ok(base + root)
    }

    fn convert(
        &mut self,
        root: roxmltree::Node,
        file: u32,
        lines: &LineIndex,
        name: &str,
        limits: &Limits,
    ) -> Result<NodeId> {
        // Iterative pre-order walk: (roxmltree node, arena id of its parent, depth).
        let mut stack: Vec<(roxmltree::Node, Option<NodeId>, usize)> = vec![(root, None, 1)];
        let mut root_id = None;
        while let Some((n, parent, depth)) = stack.pop() {
            let line = lines.line(n.range().start);
            let kind = if n.is_element() {
                if depth > limits.max_depth {
                    return Err(Error::Xml {
                        at: Location::new(name, line),
                        msg: format!(
                            "elements nested deeper than {} levels (raise the limit with --max-depth)",
                            limits.max_depth
                        ),
                    });
                }
                Kind::Element(Element {
                    name: qualified(n).into(),
                    attrs: attributes(n),
                    children: Vec::new(),
                })
            } else if n.is_text() {
                Kind::Text(n.text().unwrap_or("").into())
            } else if n.is_comment() {
                Kind::Comment(n.text().unwrap_or("").into())
            } else {
                continue;
            };
            let id = self.push(kind, file, line);
            match parent {
                Some(p) => {
                    if let Kind::Element(e) = &mut self.nodes[p as usize].kind {
                        e.children.push(id);
                    }
                }
                None => root_id = Some(id),
            }
            if n.is_element() {
                // Push children in reverse so that they are visited (and appended) in order.
                let kids: Vec<_> = n.children().collect();
                for c in kids.into_iter().rev() {
                    stack.push((c, Some(id), depth + 1));
                }
            }
        }
        Ok(root_id.unwrap_or(0))
    }
}

/// A parsed document: its nodes (ids from 0) and its root.
type ParsedDoc = (std::rc::Rc<Vec<Node>>, NodeId);

/// Converted documents: text → (name, depth limit, document).
type DocCache = rustc_hash::FxHashMap<String, Vec<(String, usize, ParsedDoc)>>;

thread_local! {
    /// Converted documents by text, then name and depth limit; see [`Dom::parse`].
    static PARSED_DOCS: std::cell::RefCell<DocCache> = std::cell::RefCell::new(DocCache::default());
}

/// Parses XML text with an error naming the file, line and column.
pub fn parse_xml<'i>(text: &'i str, file: &str) -> Result<roxmltree::Document<'i>> {
    let opts = roxmltree::ParsingOptions {
        allow_dtd: false,
        ..Default::default()
    };
    roxmltree::Document::parse_with_options(text, opts).map_err(|e| {
        let pos = e.pos();
        let mut msg = e.to_string();
        if let roxmltree::Error::UnknownNamespace(p, _) = &e {
            msg = format!(
                "{msg} (declare it on <robot>, e.g. xmlns:{p}=\"{}\")",
                match p.as_str() {
                    "drake" => "http://drake.mit.edu",
                    "xacro" => "http://www.ros.org/wiki/xacro",
                    "truckdyn" => crate::model::TRUCKDYN_NS,
                    _ => "...",
                }
            );
        }
        Error::Xml {
            at: Location::new(file, pos.row),
            msg,
        }
    })
}

/// The prefix of a node's namespace as written in the source (`xacro`, `drake`, ...).
pub fn prefix_of<'a>(node: roxmltree::Node<'a, '_>) -> Option<&'a str> {
    node.tag_name()
        .namespace()
        .and_then(|ns| node.lookup_prefix(ns))
}

fn qualified(n: roxmltree::Node) -> String {
    match prefix_of(n) {
        Some(p) => format!("{p}:{}", n.tag_name().name()),
        None => n.tag_name().name().to_string(),
    }
}

fn attributes(n: roxmltree::Node) -> Vec<(Rc<str>, Rc<str>)> {
    let mut out: Vec<(Rc<str>, Rc<str>)> = Vec::new();
    // Namespace declarations made on this element (those not inherited unchanged).
    let inherited: Vec<(Option<&str>, &str)> = n
        .parent_element()
        .map(|p| p.namespaces().map(|ns| (ns.name(), ns.uri())).collect())
        .unwrap_or_default();
    for ns in n.namespaces() {
        if ns.name() == Some("xml") {
            continue;
        }
        if !inherited.contains(&(ns.name(), ns.uri())) {
            let key = match ns.name() {
                Some(p) => format!("xmlns:{p}"),
                None => "xmlns".to_string(),
            };
            out.push((key.into(), ns.uri().into()));
        }
    }
    for a in n.attributes() {
        let name = match a.namespace().and_then(|ns| n.lookup_prefix(ns)) {
            Some(p) => format!("{p}:{}", a.name()),
            None => a.name().to_string(),
        };
        out.push((name.into(), a.value().into()));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_index_counts_lines() {
        let l = LineIndex::new("a\nbc\n\nd");
        assert_eq!(l.line(0), 1);
        assert_eq!(l.line(2), 2);
        assert_eq!(l.line(5), 3);
        assert_eq!(l.line(6), 4);
    }

    #[test]
    fn deep_documents_are_refused_without_recursion() {
        let n = 100_000;
        let s = format!("<robot>{}{}</robot>", "<a>".repeat(n), "</a>".repeat(n));
        let mut dom = Dom::default();
        let e = dom
            .parse(&s, 0, "deep.urdf", &Limits::default())
            .err()
            .unwrap();
        assert!(e.to_string().contains("--max-depth"), "{e}");
    }
}
