"""The language: reader (lark grammar), treeify (arity), compiler (trees → Python)."""
