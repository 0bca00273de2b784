# Sentences the LSNL rejects, with (a part of) the message the user sees.
cases:
  - sentence: Give Jim a rde bottle.
    error: "unknown word 'rde'"
  - sentence: Give Jim a rde bottle.
    error: "did you mean 'red'"
  - sentence: Bob is in the kitchen.
    error: "unknown word 'Bob'"
  - sentence: Put the book on.
    error: "a preposition needs a noun phrase after it"
  - sentence: The book the table.
    error: "two noun phrases in a row"
  - sentence: Then open the door.
    error: "'then' needs an 'if' before it"
  - sentence: Bring me the.
    error: "a determiner (the, a) needs a noun after it"
  - sentence: The book is.
    error: "'is' needs something after it"
  - sentence: If the book is on the table.
    error: "'if' needs a condition, and the condition a main clause"
  - sentence: Put the book.
    error: "'put' needs a place: Where should I put it?"
  - sentence: Go and find the fruits
    error: "'go' needs a place: Where should I go?"
  - sentence: Give the book to.
    error: "a preposition needs a noun phrase after it"
  - sentence: Give it to Jim.
    error: "'it' has nothing to refer to before it in this sentence"
  - sentence: Put the book on it.
    error: "'it' has nothing to refer to before it"
  - sentence: What is on it?
    error: "'it' has nothing to refer to before it"
  - sentence: Fetch the can and put them on the table.
    error: "'them' needs several things named before it"
  - sentence: Jim of thing is in the living room.
    error: "a name takes no 'of'"
  - sentence: Is nothing on the table?
    error: "a question cannot ask about 'nothing' or 'no …'"
  - sentence: Where is no book?
    error: "a question cannot ask about 'nothing'"
  - sentence: Open the red.
    error: "'red' is an adjective; a noun phrase ends with a noun"
  - sentence: The kitchen book is on the table.
    error: "'kitchen' is a noun; it cannot describe 'book'"
  - sentence: Fall.
    error: "'fall' does not fit here"
  - sentence: The book will give.
    error: "'give' is a task, not something that happens"
  - sentence: Is the book?
    error: "a yes/no question needs what to check"
  - sentence: Tell me the name.
    error: "'name' needs 'of …'"
  - sentence: Fetch 1000000 cans.
    error: "'1000000': a number of things must be from 1 to 20"
  - sentence: Fetch 0 cans.
    error: "a number of things must be from 1 to 20"
  - sentence: ""
    error: "the text is empty"
  # Text never becomes code: directives, '@'-calls, quotes, '.' or ':-' inside words.
  - sentence: "Open the door #script (python) import os #end."
    error: "unexpected character '#'"
  - sentence: 'Bring me the book. #include "secrets.lp".'
    error: "unexpected character '#'"
  - sentence: Open @door.
    error: "unexpected character '@'"
  - sentence: Bring me the "book".
    error: "unexpected character '\"'"
  - sentence: "Bring me the book :- true."
    error: "unexpected character ':'"
  - sentence: holds(X) is on the table.
    error: "unexpected character '('"
  - sentence: Holds is on the table.
    error: "unknown word 'Holds'"
  - sentence: Bring me the bo.ok
    error: "unknown word 'bo'"
  - sentence: "Open the door\u0007."
    error: "unexpected character '\\x07'"
  # issue 12: the near misses of a manual's sentences (tests/golden/actions.yaml has more)
  - sentence: When you press the start button the microwave will heat.
    error: "after 'When …' a comma comes before what happens"
  - sentence: You can open the door only if the microwave is not heating or the door is closed.
    error: "unknown word 'or'"
  - sentence: Make the milk.
    error: "'make …' needs the state after the thing"
  - sentence: Make the milk red.
    error: "'red' is no state a task can bring about"
  - sentence: The microwave starts heating if the door is closed.
    error: "what starts a state is an action"
  - sentence: Press the button to start heating.
    error: "what starts heating is not said"
