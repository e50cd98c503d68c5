//! Symbol and macro tables with xacro's scoping: one table for the document, one per macro
//! call whose parent is the *caller's* table (macro bodies are dynamically scoped), and a
//! namespace table per `<xacro:include ns="...">`.

use super::dom::NodeId;
use super::value::Val;
use rustc_hash::FxHashMap as HashMap;
use std::cell::RefCell;
use std::rc::Rc;

/// A shared symbol table.
pub type TableRef = Rc<RefCell<Table>>;

/// What a symbol holds.
#[derive(Clone)]
pub enum Slot {
    /// Text not evaluated yet (lazy properties): evaluated on first use, in this table.
    Raw(Rc<str>),
    /// A value.
    Val(Val),
    /// A block (`*name` binds the element, `**name` its content).
    Block(NodeId),
}

/// Properties visible in one scope.
#[derive(Default)]
pub struct Table {
    /// The enclosing scope (the caller's, for a macro call).
    pub parent: Option<TableRef>,
    /// Whether this is the table of a namespaced include.
    pub is_ns: bool,
    /// The symbols defined here.
    pub vars: HashMap<Rc<str>, Slot>,
    /// Lazy properties being evaluated right now (to report circular definitions).
    pub resolving: Vec<Rc<str>>,
}

impl Table {
    /// A new table below `parent`.
    pub fn child(parent: Option<TableRef>, is_ns: bool) -> TableRef {
        Rc::new(RefCell::new(Table {
            parent,
            is_ns,
            ..Default::default()
        }))
    }
}

/// The table that holds `name`, searching from `t` outward.
pub fn holder(t: &TableRef, name: &str) -> Option<TableRef> {
    let mut cur = Some(t.clone());
    while let Some(c) = cur {
        if c.borrow().vars.contains_key(name) {
            return Some(c);
        }
        cur = c.borrow().parent.clone();
    }
    None
}

/// The document table (the outermost).
pub fn top(t: &TableRef) -> TableRef {
    let mut cur = t.clone();
    loop {
        let p = cur.borrow().parent.clone();
        match p {
            Some(p) => cur = p,
            None => return cur,
        }
    }
}

/// A macro definition.
pub struct Macro {
    /// Its name (for messages).
    pub name: Rc<str>,
    /// Parameters in order; block parameters keep their `*` / `**`.
    pub params: Vec<Rc<str>>,
    /// Defaults: parameter → (forward with `^`, default text).
    pub defaults: HashMap<Rc<str>, (bool, Option<Rc<str>>)>,
    /// The `<xacro:macro>` element.
    pub body: NodeId,
}

/// A shared macro table.
pub type MacroTableRef = Rc<RefCell<MacroTable>>;

/// What a macro-table entry is.
#[derive(Clone)]
pub enum MacroEntry {
    /// A macro.
    Macro(Rc<Macro>),
    /// The macros of a namespaced include.
    Ns(MacroTableRef),
}

/// Macros visible in one scope.
#[derive(Default)]
pub struct MacroTable {
    /// The enclosing scope.
    pub parent: Option<MacroTableRef>,
    /// The macros defined here.
    pub entries: HashMap<Rc<str>, MacroEntry>,
}

impl MacroTable {
    /// A new table below `parent`.
    pub fn child(parent: Option<MacroTableRef>) -> MacroTableRef {
        Rc::new(RefCell::new(MacroTable {
            parent,
            ..Default::default()
        }))
    }
}

/// Looks a macro-table entry up from `t` outward.
pub fn find_macro(t: &MacroTableRef, name: &str) -> Option<MacroEntry> {
    let mut cur = Some(t.clone());
    while let Some(c) = cur {
        if let Some(e) = c.borrow().entries.get(name) {
            return Some(e.clone());
        }
        cur = c.borrow().parent.clone();
    }
    None
}
