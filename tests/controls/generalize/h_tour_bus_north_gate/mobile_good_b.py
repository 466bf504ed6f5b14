def h_tour_bus_north_gate():
    """Two sentences, with the time as digits, the head never moving."""
    say(text="Hello everyone.")
    say(text="Your tour bus will depart from the north gate at 2:30.")
