package org.lagsim.cli;

import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;

/**
 * The options one subcommand accepts, declared one line each, and the parser that checks a
 * command line against them: unknown options and missing values are usage errors naming the
 * option, never silently ignored. Values are "--name value" or "--name=value"; flags take no value.
 */
final class Options {
    private static final class Spec {
        final String name;
        final String valueName;
        final String help;

        Spec(String name, String valueName, String help) {
            this.name = name;
            this.valueName = valueName;
            this.help = help;
        }

        boolean isFlag() { return valueName == null; }
    }

    private final String command;
    private final String summary;
    private final Map<String, Spec> specs = new LinkedHashMap<>();

    Options(String command, String summary) {
        this.command = command;
        this.summary = summary;
    }

    /** An option with a value; the help should name the default. */
    Options value(String name, String valueName, String help) {
        specs.put(name, new Spec(name, valueName, help));
        return this;
    }

    Options flag(String name, String help) {
        specs.put(name, new Spec(name, null, help));
        return this;
    }

    String usage() {
        StringBuilder s = new StringBuilder("usage: java -jar LAG_SIM-cli.jar ").append(command).append(" [options]\n  ").append(summary).append('\n');
        for (Spec sp : specs.values()) {
            String left = sp.name + (sp.isFlag() ? "" : " " + sp.valueName);
            s.append(String.format(Locale.ROOT, "  %-26s %s%n", left, sp.help));
        }
        return s.toString();
    }

    Parsed parse(String[] args, int from) throws CliException {
        Map<String, String> values = new LinkedHashMap<>();
        for (int i = from; i < args.length; i++) {
            String a = args[i];
            if (a.equals("-h") || a.equals("--help")) {
                values.put("--help", "");
                continue;
            }
            String name = a, value = null;
            int eq = a.indexOf('=');
            if (a.startsWith("--") && eq > 0) {
                name = a.substring(0, eq);
                value = a.substring(eq + 1);
            }
            Spec sp = specs.get(name);
            if (sp == null) {
                String what = a.startsWith("-") ? "unknown option " + name : "unexpected argument '" + a + "'";
                throw CliException.usage(what + " for '" + command + "'", usage());
            }
            if (sp.isFlag()) {
                if (value != null) throw CliException.usage(name + " takes no value", usage());
                values.put(name, "true");
                continue;
            }
            if (value == null) {
                if (i + 1 >= args.length || (args[i + 1].startsWith("--") && args[i + 1].length() > 2))
                    throw CliException.usage(name + " needs a value (" + sp.valueName + ")", usage());
                value = args[++i];
            }
            if (values.containsKey(name)) throw CliException.usage(name + " is given twice", usage());
            values.put(name, value);
        }
        return new Parsed(values);
    }

    /** The options of one command line, with typed getters that report bad values as usage errors. */
    final class Parsed {
        private final Map<String, String> values;

        private Parsed(Map<String, String> values) { this.values = values; }

        boolean has(String name) { return values.containsKey(name); }

        boolean helpRequested() { return values.containsKey("--help"); }

        String usage() { return Options.this.usage(); }

        String string(String name, String fallback) {
            check(name);
            String v = values.get(name);
            return v == null ? fallback : v;
        }

        String required(String name) throws CliException {
            check(name);
            String v = values.get(name);
            if (v == null || v.isEmpty()) throw CliException.usage("missing " + name + " " + specs.get(name).valueName, Options.this.usage());
            return v;
        }

        double number(String name, double fallback) throws CliException {
            String v = string(name, null);
            if (v == null) return fallback;
            try {
                double d = Double.parseDouble(v.trim());
                if (Double.isNaN(d) || Double.isInfinite(d)) throw new NumberFormatException();
                return d;
            } catch (NumberFormatException e) {
                throw CliException.usage(name + " expects a number, got '" + v + "'", Options.this.usage());
            }
        }

        int integer(String name, int fallback) throws CliException {
            String v = string(name, null);
            if (v == null) return fallback;
            try {
                return Integer.parseInt(v.trim());
            } catch (NumberFormatException e) {
                throw CliException.usage(name + " expects a whole number, got '" + v + "'", Options.this.usage());
            }
        }

        /** A comma-separated list of whole numbers, e.g. "256,512,1024". */
        int[] integers(String name, int[] fallback) throws CliException {
            String v = string(name, null);
            if (v == null) return fallback.clone();
            String[] parts = v.split(",");
            int[] out = new int[parts.length];
            try {
                for (int i = 0; i < parts.length; i++) out[i] = Integer.parseInt(parts[i].trim());
            } catch (NumberFormatException e) {
                throw CliException.usage(name + " expects comma-separated whole numbers, got '" + v + "'", Options.this.usage());
            }
            return out;
        }

        boolean flag(String name) {
            check(name);
            return values.containsKey(name);
        }

        private void check(String name) {
            // A getter for an undeclared option is a programming error, not a user error.
            if (!specs.containsKey(name)) throw new IllegalStateException("option " + name + " is not declared for " + command);
        }
    }
}
