// three.js ships no type declarations (they are the separate @types/three, not a dependency
// here): the bench page uses it untyped.
declare module 'three';
