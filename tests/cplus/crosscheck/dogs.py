"""dogs.cp by hand: feeding one dog feeds it, feeding both at once feeds neither."""
from common import check
domain = """
dog(rex;fido). time(0..n). step(0..n-1).
{ fed(D,0) } :- dog(D).
{ wet(D,0) } :- dog(D).
{ feed(D,T) } :- dog(D), step(T).
{ rain(T) } :- step(T).
broken(T) :- feed(rex,T), feed(fido,T).
fed(D,T+1) :- feed(D,T), not broken(T).
fed(D,T+1) :- fed(D,T), step(T).
wet(D,T+1) :- wet(D,T), step(T).
{ wet(D,T+1) } :- rain(T), dog(D).
{ bark(D,T) } :- dog(D), step(T), not fed(D,T).
#show fed/2. #show wet/2. #show feed/2. #show rain/1. #show bark/2. #show broken/1.
"""
start = ":- fed(rex,0). :- fed(fido,0). :- wet(rex,0). :- wet(fido,0)."
check("dogs.cp", domain, {
    "0": (start + ":- not fed(rex,1). :- not fed(fido,1).", [1]),
    "1": (start + ":- not fed(rex,1). :- fed(fido,1).", [1]),
    "wet": (":- wet(rex,0). :- wet(fido,0). :- not fed(rex,0). :- not fed(fido,0). :- feed(D,0). :- feed(D,1)."
            ":- not wet(rex,n). :- wet(fido,n).", [2]),
})
