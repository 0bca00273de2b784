# Action descriptions in Chinese (issue 12's manual sentences): what pressing a button
# does when the microwave is in a state. Only effects of actions so far; README says
# what is not covered yet.
pairs:
  - sentence: 如果微波炉的门关着，你按开始键，微波炉就会加热。
    english: If you press the start button when the door of the microwave is closed, the microwave will heat.
  - sentence: 如果你按开始键，并且微波炉的门关着，那么微波炉会加热。
    english: If the door of the microwave is closed and you press the start button, the microwave will heat.
