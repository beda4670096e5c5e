// wgsl_reflect 1.6's package "main" is a CommonJS file in a "type": "module" package, which Node
// cannot load; the tests import its ES module file by path, typed as the package.
declare module 'wgsl_reflect/wgsl_reflect.module.js' {
  export * from 'wgsl_reflect';
}
