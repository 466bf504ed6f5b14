def h_tour_bus_north_gate():
    """Announce the bus, the gate and the time, head kept still."""
    say(text="Attention, visitors: the tour bus leaves from the north gate at half past two.")
