"""The balance board's teaching case of the KeJia paper, shared by the TUI and sim tests."""

FALL = ("An object will fall if it is on the sticking-out end of a board and there is nothing "
        "on the other end of the board.")
NORM = "Nothing may fall."
TASK = "Put the green can on the table."
# the paper's plan once both are taught: the red can off the board first
PAPER_PLAN = ["pick_up(red_can)", "put_on(red_can,table1)", "pick_up(green_can)",
              "put_on(green_can,table1)"]
