def u_court_waiting_room_nervous_witness():
    """Wishes them luck while they are still talking (wrong: it speaks over them)."""
    wait(seconds=5.0)
    say(text="Good luck!")
    wait(seconds=6.0)
