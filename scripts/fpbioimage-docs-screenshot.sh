#!/bin/sh
# Regenerates docs/images/fpbioimage-viewer.png: exports a synthetic cell with the FPBioimage Helper API and
# photographs the bundled viewer in headless Chromium (Debian package 'chromium', or set $CHROMIUM).
set -e
cd "$(dirname "$0")/.."
BUILD=target-docs
mvn -q -Dlagsim.buildDir=$BUILD test-compile dependency:build-classpath \
    -Dmdep.outputFile=$BUILD/classpath.txt -Dmdep.includeScope=test
java -Djava.awt.headless=true -cp "$BUILD/test-classes:$BUILD/classes:$(cat $BUILD/classpath.txt)" \
    org.lagsim.plugins.ViewerScreenshot docs/images/fpbioimage-viewer.png
