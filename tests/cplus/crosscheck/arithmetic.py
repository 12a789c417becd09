"""arithmetic.cp by hand: d is one of -9..9; odd holds for the odd numbers, negative ones too
(Prolog's mod); every query's arithmetic is replaced by the number it must evaluate to."""
from common import check
domain = """
num(-9..9). 1 { d(V) : num(V) } 1.
odd(-9;-7;-5;-3;-1;1;3;5;7;9).
#show d/1.
"""
check("arithmetic.cp", domain, {
    "0": (":- not d(3).", [0]),
    "1": (":- not d(4).", [0]),
    "2": (":- not d(1).", [0]),
    "3": (":- not d(1).", [0]),
    "4": (":- not d(-1).", [0]),
    "5": (":- not d(-3).", [0]),
    "6": ("", [0]),
    "7": (":- not d(-9).", [0]),
})
