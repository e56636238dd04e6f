// A module resolve hook for node: maps the page's absolute import '/protocol/X' (the server
// serves protocol/js/ there) to the repository's protocol/js/X.
export async function resolve(specifier, context, next) {
  if (specifier.startsWith('/protocol/')) {
    return next(new URL(`../../../protocol/js/${specifier.slice('/protocol/'.length)}`, import.meta.url).href, context);
  }
  return next(specifier, context);
}
