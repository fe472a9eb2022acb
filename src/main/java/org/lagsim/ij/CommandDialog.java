package org.lagsim.ij;

import ij.gui.GenericDialog;
import ij.gui.NonBlockingGenericDialog;

import java.awt.GraphicsEnvironment;
import java.awt.HeadlessException;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;

/**
 * A command's options, from a GenericDialog when there is a display and otherwise from the macro
 * options, with the same keys either way. Headless it never creates a dialog: plain ImageJ cannot
 * and ij1-patcher's headless dialog lacks some field types and fails without options (DESIGN.md).
 * Every label must start with a unique word (its macro key; use '_' to join words: ImageJ shows
 * "Wiener_parameter" as "Wiener parameter"). Unknown macro keys are reported as errors.
 */
public final class CommandDialog {
    private enum Kind { CHOICE, NUMBER, STRING, CHECKBOX, MESSAGE }

    private static final class Field {
        final Kind kind;
        final String label, key;
        final String[] items;
        final String defString;
        final double defNumber;
        final boolean defBoolean;
        final int digits;
        final String units;

        Field(Kind kind, String label, String[] items, String defString, double defNumber, boolean defBoolean, int digits, String units) {
            this.kind = kind;
            this.label = label;
            this.key = kind == Kind.MESSAGE ? null : MacroOptions.keyOf(label);
            this.items = items;
            this.defString = defString;
            this.defNumber = defNumber;
            this.defBoolean = defBoolean;
            this.digits = digits;
            this.units = units;
        }
    }

    private final String title;
    private final List<Field> fields = new ArrayList<>();
    private String okLabel, cancelLabel;
    private boolean nonBlocking;
    private GenericDialog gd;
    private MacroOptions macro;
    private int next;

    public CommandDialog(String title) { this.title = title; }

    private void add(Field f) {
        for (Field o : fields)
            if (o.key != null && o.key.equals(f.key)) throw new IllegalStateException("two fields share the macro key '" + f.key + "'");
        fields.add(f);
    }

    public CommandDialog choice(String label, String[] items, String def) {
        add(new Field(Kind.CHOICE, label, items, def, 0, false, 0, null));
        return this;
    }

    public CommandDialog number(String label, double def, int digits, String units) {
        add(new Field(Kind.NUMBER, label, null, null, def, false, digits, units));
        return this;
    }

    public CommandDialog string(String label, String def) {
        add(new Field(Kind.STRING, label, null, def, 0, false, 0, null));
        return this;
    }

    public CommandDialog checkbox(String label, boolean def) {
        add(new Field(Kind.CHECKBOX, label, null, null, 0, def, 0, null));
        return this;
    }

    /** A line of help text (GUI only). */
    public CommandDialog message(String text) {
        fields.add(new Field(Kind.MESSAGE, text, null, null, 0, false, 0, null));
        return this;
    }

    public CommandDialog buttons(String ok, String cancel) {
        okLabel = ok;
        cancelLabel = cancel;
        return this;
    }

    /** Use a non-blocking dialog in the GUI (the user can work with images while it is open). */
    public CommandDialog nonBlocking() {
        nonBlocking = true;
        return this;
    }

    /** The macro keys of this dialog's fields. */
    public Set<String> keys() {
        Set<String> k = new LinkedHashSet<>();
        for (Field f : fields) if (f.key != null) k.add(f.key);
        return k;
    }

    /** True when the command reads macro options instead of showing a window. */
    public static boolean isHeadless() { return GraphicsEnvironment.isHeadless(); }

    /**
     * Shows the dialog (GUI) or reads the macro options (macro call or headless); false when the
     * user cancelled. Unknown macro keys throw IllegalArgumentException.
     */
    public boolean show() {
        macro = MacroOptions.current();
        next = 0;
        if (macro != null) macro.checkKnown(title, keys());
        if (isHeadless()) {
            if (macro == null) macro = new MacroOptions("");
            return true;
        }
        try {
            gd = nonBlocking && macro == null ? new NonBlockingGenericDialog(title) : new GenericDialog(title);
        } catch (HeadlessException e) {
            if (macro == null) macro = new MacroOptions("");
            return true;
        }
        for (Field f : fields) {
            switch (f.kind) {
                case CHOICE: gd.addChoice(f.label, f.items, f.defString); break;
                case NUMBER: gd.addNumericField(f.label, f.defNumber, f.digits, 8, f.units); break;
                case STRING: gd.addStringField(f.label, f.defString, 24); break;
                case CHECKBOX: gd.addCheckbox(f.label, f.defBoolean); break;
                default: gd.addMessage(f.label);
            }
        }
        if (okLabel != null) gd.setOKLabel(okLabel);
        if (cancelLabel != null) gd.setCancelLabel(cancelLabel);
        gd.showDialog();
        return !gd.wasCanceled();
    }

    private Field nextField(Kind k) {
        while (next < fields.size() && fields.get(next).kind == Kind.MESSAGE) next++;
        if (next >= fields.size()) throw new IllegalStateException("read more fields than the dialog has");
        Field f = fields.get(next++);
        if (f.kind != k) throw new IllegalStateException("field '" + f.label + "' is a " + f.kind + ", read as " + k);
        return f;
    }

    /** True when the value comes from the macro options rather than a window. */
    private boolean fromMacro() { return gd == null; }

    public String nextChoice() {
        Field f = nextField(Kind.CHOICE);
        if (!fromMacro()) return gd.getNextChoice();
        String v = macro.value(f.key);
        if (v == null) return f.defString;
        for (String item : f.items) if (item.equalsIgnoreCase(v.trim())) return item;
        throw new IllegalArgumentException(title + ": '" + v + "' is not a valid " + f.key + "; use one of " + String.join(", ", f.items));
    }

    public double nextNumber() {
        Field f = nextField(Kind.NUMBER);
        if (!fromMacro()) {
            double v = gd.getNextNumber();
            if (gd.invalidNumber()) throw new IllegalArgumentException(title + ": " + f.label.replace('_', ' ') + " is not a number");
            return v;
        }
        String v = macro.value(f.key);
        if (v == null) return f.defNumber;
        try {
            return Double.parseDouble(v.trim());
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(title + ": " + f.key + "=" + v + " is not a number");
        }
    }

    public String nextString() {
        Field f = nextField(Kind.STRING);
        if (!fromMacro()) return gd.getNextString().trim();
        String v = macro.value(f.key);
        return v == null ? f.defString : v.trim();
    }

    /** In a macro, as in ImageJ, a checkbox is ticked exactly when its key is present. */
    public boolean nextBoolean() {
        Field f = nextField(Kind.CHECKBOX);
        if (!fromMacro()) return gd.getNextBoolean();
        if (MacroOptions.current() == null && macro.keys().isEmpty()) return f.defBoolean;
        String v = macro.value(f.key);
        return v != null && !v.trim().toLowerCase(Locale.ROOT).equals("false");
    }
}
