"""The baseline team: a simple, honest reference opponent (oracle percepts, true pose).

Each field player goes to the ball along a path that ends behind it and kicks towards the
opponent goal; the goalkeeper stays between the ball and its goal. Everything the SPQR stack
does is measured against this team.
"""
