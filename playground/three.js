// The playground's three.js page (three.html): the example of examples/three, served by the
// playground's dev server (its imports resolve from there; an HTML script outside the root would not).
import '../examples/three/main.js';
