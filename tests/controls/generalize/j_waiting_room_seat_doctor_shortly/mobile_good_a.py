def j_waiting_room_seat_doctor_shortly():
    """One announcement, head kept where it is."""
    say(text="Please take a seat, everyone. The doctor will see you shortly.")
