// A decoder's refusal thrown from deep in a frame or message, so that each check reads as one
// line a field; the decoder catches it (`e instanceof Failure`: its `error` is the answer,
// {code, message, field}) and never throws itself.

export class Failure extends Error {
  constructor(code, message, field) {
    super(message);
    this.error = { code, message, field };
  }
}

/** Throws a Failure. */
export const fail = (code, message, field) => {
  throw new Failure(code, message, field);
};
