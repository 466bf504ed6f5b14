def h_tour_bus_north_gate():
    """Gives the wrong time (half past three)."""
    say(text="Attention, visitors: the tour bus leaves from the north gate at half past three.")
