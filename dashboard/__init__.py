"""The treadex Panel app (arrives with the dashboard issue); holds no physics."""
